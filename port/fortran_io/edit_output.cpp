// Output editing, X3.9-1978 13.5.9: Iw and Fw.d, right-justified in w
// columns, w asterisks when the item does not fit.
//
// Fw.d rounds the exact binary value to d decimals, ties to even. fmt's
// "{:.{}f}" does exactly that (checked on 0.5, 1.5, 2.5 at .0 and on
// 0.015625 at .5, and by output.tsv: thousands of values against both
// runtimes). A float widens to double exactly, so one path serves both.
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

#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cmath>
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
    if (std::isnan(value))
      text = negative ? "-nan" : "nan";
    else
      text = negative ? "-inf" : "inf";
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
constexpr std::array<double, 23> powers_of_ten = {
    1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
    1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

void edit_fixed(std::string& record, double value, int w, int d, Dialect dialect) {
  if (!std::isfinite(value)) {
    put_nonfinite(record, value, w, dialect);
    return;
  }
  bool negative = std::signbit(value);
  double magnitude = std::fabs(value);
  // At least w digits before the point can never fit in w columns; saves
  // formatting 1e38 to 39 digits only to throw them away.
  if (w < static_cast<int>(powers_of_ten.size()) && magnitude >= powers_of_ten[w]) {
    put_stars(record, w);
    return;
  }
  // The digits, without sign: "123.45000", "0.50000", "0" (d = 0).
  fmt::basic_memory_buffer<char, 128> digits;
  fmt::format_to(std::back_inserter(digits), "{:.{}f}", magnitude, d);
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

}  // namespace
}  // namespace detail

void edit_i(std::string& record, std::int64_t value, int w) {
  std::array<char, 24> text;
  auto result = std::to_chars(text.data(), text.data() + text.size(), value);
  detail::put_justified(record, std::string_view(text.data(), result.ptr - text.data()), w);
}

void edit_f(std::string& record, float value, int w, int d, Dialect dialect) {
  detail::edit_fixed(record, static_cast<double>(value), w, d, dialect);
}

void edit_f(std::string& record, double value, int w, int d, Dialect dialect) {
  detail::edit_fixed(record, value, w, d, dialect);
}

}  // namespace solwave::fio
