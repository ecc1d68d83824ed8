// Output editing, X3.9-1978 13.5.9: Iw and Fw.d, right-justified in w
// columns, w asterisks when the item does not fit.
//
// Fw.d rounds the exact binary value to d decimals, ties to even. Two paths
// do that and print the same text:
//   exact     exact_fixed.hpp, by integer arithmetic, whenever w + d <= 19
//             (every FORMAT of the program): the printout's hot path;
//   general   fmt's "{:.{}f}", which rounds the same way (checked on 0.5,
//             1.5, 2.5 at .0 and on 0.015625 at .5, and by output.tsv:
//             thousands of values against both runtimes), for any w and d.
//             A float widens to double exactly, so one path serves both.
// tests/fortran_io/edit_f_exact_test.cpp and bench/exhaustive_f_edit check
// that the two agree.
//
// What the two runtimes do differently, as measured (output.tsv):
//   optional zero   gfortran prints the "0" of "0.50000" when the field has
//                   room for it; libf2c never does when d > 0. With d = 0
//                   both print "0." (the zero is then not optional).
//   sign of zero    gfortran keeps the '-' of a negative value that prints
//                   as zero, -0.0 included ("-0.00", "-0."); libf2c drops
//                   it. gfortran then needs room for the '-' ("-.0" in F3.1,
//                   asterisks in F2.1).
//   NaN             gfortran "NaN" whatever the sign; libf2c "nan", "-nan"
//                   (glibc printf). Asterisks when narrower than the text.
//   Infinity        gfortran "Infinity"/"-Infinity" when w >= 8/9, else
//                   "Inf"/"-Inf" when w >= 3/4; libf2c "inf", "-inf".
#include "edit_output.hpp"

#include "exact_fixed.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <string_view>

namespace solwave::fio {

namespace detail {
namespace {

void put_stars(std::string& record, int w) { record.append(static_cast<std::size_t>(w), '*'); }

// text right-justified in w columns, or w asterisks when it is too long.
void put_justified(std::string& record, std::string_view text, int w) {
  if (text.size() > static_cast<std::size_t>(w)) {
    put_stars(record, w);
    return;
  }
  record.append(static_cast<std::size_t>(w) - text.size(), ' ');
  record.append(text);
}

void put_nonfinite(std::string& record, double value, int w, Dialect dialect) {
  bool negative = std::signbit(value);
  std::string_view text;
  if (dialect == Dialect::f2c) {
    if (std::isnan(value)) text = negative ? "-nan" : "nan";
    else text = negative ? "-inf" : "inf";
  } else if (std::isnan(value)) {
    text = "NaN";  // libgfortran prints no sign on a NaN
  } else if (negative) {
    text = w >= 9 ? "-Infinity" : "-Inf";
  } else {
    text = w >= 8 ? "Infinity" : "Inf";
  }
  put_justified(record, text, w);
}

// 10^k for the quick "too wide" test; doubles hold these exactly.
constexpr std::array<double, 23> powers_of_ten = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                                  1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                                  1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// Finite values only: the digits by fmt, then the field.
void edit_fixed_digits(std::string& record, double value, int w, int d, Dialect dialect) {
  bool negative = std::signbit(value);
  double magnitude = std::fabs(value);
  // The digits, without sign: "123.45000", "0.50000", "0" (d = 0).
  fmt::basic_memory_buffer<char, 128> digits;
  fmt::format_to(std::back_inserter(digits), "{:.{}f}", magnitude, d);
  // fmt 9 stops short of a precision beyond about 770 digits (F10.4315 in
  // a FORMAT: found by fuzz/format_fuzzer); the digits it leaves out are
  // zeros, as printf's "%.*f" shows for every magnitude, so put them back.
  const auto point = std::find(digits.begin(), digits.end(), '.');
  if (d > 0 && point != digits.end()) {
    const auto have = static_cast<std::size_t>(digits.end() - point) - 1;
    if (have < static_cast<std::size_t>(d)) {
      const std::string zeros(static_cast<std::size_t>(d) - have, '0');
      digits.append(zeros.data(), zeros.data() + zeros.size());
    }
  }
  std::string_view body(digits.data(), digits.size());
  std::string_view integer_part = body.substr(0, d > 0 ? body.size() - d - 1 : body.size());
  std::string_view fraction = d > 0 ? body.substr(body.size() - d) : std::string_view();

  bool zero_integer = integer_part == "0";
  bool printed_zero = zero_integer && fraction.find_first_not_of('0') == std::string_view::npos;
  bool sign = negative && !(printed_zero && dialect == Dialect::f2c);

  // X3.9-1978 13.5.9: the zero before the point is optional when the
  // integer part is zero; with d = 0 it is what makes the field a number.
  int needed = static_cast<int>(sign) + static_cast<int>(body.size()) + (d == 0 ? 1 : 0);
  bool drop_zero = zero_integer && d > 0;
  if (drop_zero) --needed;
  if (needed > w) {
    put_stars(record, w);
    return;
  }
  if (drop_zero && dialect == Dialect::gfortran && needed < w) {
    drop_zero = false;
    ++needed;
  }
  record.append(static_cast<std::size_t>(w - needed), ' ');
  if (sign) record.push_back('-');
  if (!drop_zero) record.append(integer_part);
  record.push_back('.');
  record.append(fraction);
}

// Fw.d of an item the exact path does not serve: non-finite, too wide, or
// w + d > 19.
void edit_fixed_general(std::string& record, double value, int w, int d, Dialect dialect) {
  if (!std::isfinite(value)) {
    put_nonfinite(record, value, w, dialect);
    return;
  }
  // At least w digits before the point can never fit in w columns; saves
  // formatting 1e38 to 39 digits only to throw them away.
  if (w < static_cast<int>(powers_of_ten.size()) && std::fabs(value) >= powers_of_ten[w]) {
    put_stars(record, w);
    return;
  }
  edit_fixed_digits(record, value, w, d, dialect);
}

// Whether the exact path serves the item: finite (NaN compares false) and
// |value| < 10^w, which is exact as 10^w is a double for w <= 22 and a
// float widens exactly; and w + d <= 19.
template <class Real>
bool exact_path_serves(Real value, int w, int d) {
  return w + d <= exact_fixed_max_digits &&
         std::fabs(static_cast<double>(value)) < powers_of_ten[w];
}

template <class Real>
void edit_fixed(std::string& record, Real value, int w, int d, Dialect dialect) {
  if (exact_path_serves(value, w, d)) edit_fixed_exact(record, value, w, d, dialect);
  else edit_fixed_general(record, static_cast<double>(value), w, d, dialect);
}

template <class Real>
void write_fixed(char* out, Real value, int w, int d, Dialect dialect) {
  if (exact_path_serves(value, w, d)) {
    write_fixed_exact(out, value, w, d, dialect);
    return;
  }
  std::string field;
  edit_fixed_general(field, static_cast<double>(value), w, d, dialect);
  std::memcpy(out, field.data(), field.size());
}

}  // namespace

void edit_f_general(std::string& record, double value, int w, int d, Dialect dialect) {
  edit_fixed_general(record, value, w, d, dialect);
}

static_assert(write_f_room >= exact_fixed_room);

void write_f(char* out, float value, int w, int d, Dialect dialect) {
  write_fixed(out, value, w, d, dialect);
}

void write_f(char* out, double value, int w, int d, Dialect dialect) {
  write_fixed(out, value, w, d, dialect);
}

}  // namespace detail

void edit_i(std::string& record, std::int64_t value, int w) {
  std::array<char, 24> text;
  auto result = std::to_chars(text.data(), text.data() + text.size(), value);
  detail::put_justified(record, std::string_view(text.data(), result.ptr - text.data()), w);
}

void edit_f(std::string& record, float value, int w, int d, Dialect dialect) {
  detail::edit_fixed(record, value, w, d, dialect);
}

void edit_f(std::string& record, double value, int w, int d, Dialect dialect) {
  detail::edit_fixed(record, value, w, d, dialect);
}

namespace {
template <class Real>
bool prints_a_number(Real value, int w, int d, Dialect dialect) {
  if (!std::isfinite(value)) return false;
  // A field that does not fit is all asterisks; a number has none.
  std::string field;
  detail::edit_fixed(field, value, w, d, dialect);
  return !field.empty() && field.front() != '*';
}
}  // namespace

bool f_prints_a_number(float value, int w, int d, Dialect dialect) {
  return prints_a_number(value, w, d, dialect);
}

bool f_prints_a_number(double value, int w, int d, Dialect dialect) {
  return prints_a_number(value, w, d, dialect);
}

double f_number_bound(int w, int d) {
  const int digits = w - d - 2;
  if (digits < 1) return 0;
  return detail::powers_of_ten[static_cast<std::size_t>(std::min(digits, 22))] - 1;
}

}  // namespace solwave::fio
