// Punching values so that they read back exactly (the deck around them is
// punch_cards.cpp).
//
// A REAL field is punched as the decimal given, rewritten without changing
// its value: no '+', no leading zeros, no trailing zeros after the point,
// always a point (X3.9-1978 13.5.9.1: without one the last d digits would
// be decimals). Where that is wider than the field, an exponent
// ("15.E-11") is tried, then the shortest decimal that reads as the same
// REAL (the float nearest the one given, as std::to_chars finds it); a
// value none of them fits is refused. Every text is read back with the
// program's own conversion, blanks ignored and blanks as zeros, and must
// give the same REAL as the decimal given, bit for bit.
#include "tools/punch.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "fortran_io/deck_error.hpp"
#include "fortran_io/edit_input.hpp"

namespace solwave::tools {

namespace {

// A decimal as digits * 10^exponent, digits without leading or trailing
// zeros ("" for zero).
struct Decimal {
  bool negative = false;
  std::string digits;
  int exponent = 0;
};

std::string trim(const std::string& text) {
  std::size_t first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

[[noreturn]] void refuse(const std::string& message) { throw PunchError("", message); }

Decimal parse_decimal(const std::string& given, const std::string& variable) {
  const std::string text = trim(given);
  Decimal d;
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) d.negative = text[i++] == '-';
  std::string mantissa;
  int fraction = 0;
  bool point = false, any = false;
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (c >= '0' && c <= '9') {
      mantissa += c;
      any = true;
      if (point) ++fraction;
    } else if (c == '.' && !point) {
      point = true;
    } else {
      break;
    }
  }
  long exponent = 0;
  if (any && i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool negative = false;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
    const std::size_t start = i;
    for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i)
      if (exponent < 100000) exponent = exponent * 10 + (text[i] - '0');
    if (i == start) any = false;
    if (negative) exponent = -exponent;
  }
  if (!any || i != text.size())
    refuse(fmt::format("{} = \"{}\" is not a decimal number", variable, fio::printable(given)));
  std::size_t first = mantissa.find_first_not_of('0');
  mantissa = first == std::string::npos ? std::string() : mantissa.substr(first);
  exponent -= fraction;
  while (!mantissa.empty() && mantissa.back() == '0') {
    mantissa.pop_back();
    ++exponent;
  }
  if (exponent > 1000 || exponent < -1000)
    refuse(fmt::format("{} = {} is out of the range of a REAL", variable, given));
  d.digits = mantissa;
  d.exponent = static_cast<int>(exponent);
  return d;
}

// The REAL the decimal denotes, correctly rounded as the program reads it.
float nearest_real(const Decimal& d, const std::string& variable, const std::string& given) {
  if (d.digits.empty()) return d.negative ? -0.0f : 0.0f;
  const std::string text = fmt::format("{}e{}", d.digits, d.exponent);
  float value = 0;
  auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec == std::errc::result_out_of_range || std::isinf(value) ||
      (value == 0 && !d.digits.empty()))
    refuse(
        fmt::format("{} = {} is out of the range of a REAL (single precision)", variable, given));
  return d.negative ? -value : value;
}

std::string sign(const Decimal& d) { return d.negative ? "-" : ""; }

// "1500.", ".015", "1.5", "0." (as ".0" would be wider than needed: "0.").
std::string plain(const Decimal& d) {
  if (d.digits.empty()) return sign(d) + "0.";
  const int length = static_cast<int>(d.digits.size());
  if (d.exponent >= 0) return sign(d) + d.digits + std::string(d.exponent, '0') + ".";
  const int before = length + d.exponent;  // digits before the point
  if (before <= 0) return sign(d) + "." + std::string(-before, '0') + d.digits;
  return sign(d) + d.digits.substr(0, before) + "." + d.digits.substr(before);
}

// The shorter of "15.E-11" and ".15E-9".
std::string with_exponent(const Decimal& d) {
  if (d.digits.empty()) return plain(d);
  const int length = static_cast<int>(d.digits.size());
  std::string a = sign(d) + d.digits + ".E" + std::to_string(d.exponent);
  std::string b = sign(d) + "." + d.digits + "E" + std::to_string(d.exponent + length);
  return b.size() < a.size() ? b : a;
}

bool reads_back(const std::string& text, int width, int digits, float target) {
  const std::string field = std::string(width - text.size(), ' ') + text;
  for (fio::BlankMode blank : {fio::BlankMode::null, fio::BlankMode::zero}) {
    float value = 0;
    fio::InputConversionError error;
    if (!fio::convert_f(field, digits, blank, value, error, fio::FieldSource::external_record))
      return false;
    std::uint32_t a, b;
    std::memcpy(&a, &value, sizeof a);
    std::memcpy(&b, &target, sizeof b);
    if (a != b) return false;
  }
  return true;
}

}  // namespace

std::string punch_real(const std::string& given, int width, int digits,
                       const std::string& variable) {
  const Decimal d = parse_decimal(given, variable);
  const float target = nearest_real(d, variable, given);
  std::vector<std::string> candidates{plain(d)};
  // With d = 0 an integer needs no point: "-1000" fits F5.0, "-1000." not.
  if (digits == 0 && d.exponent >= 0 && !d.digits.empty())
    candidates.push_back(sign(d) + d.digits + std::string(d.exponent, '0'));
  candidates.push_back(with_exponent(d));
  // The shortest decimal of the same REAL.
  char buffer[64];
  auto end = std::to_chars(buffer, buffer + sizeof buffer, target).ptr;
  const Decimal shortest = parse_decimal(std::string(buffer, end), variable);
  candidates.push_back(plain(shortest));
  candidates.push_back(with_exponent(shortest));
  const std::size_t fits = static_cast<std::size_t>(width);
  for (const std::string& text : candidates)
    if (text.size() <= fits && reads_back(text, width, digits, target)) return text;
  refuse(fmt::format("{} = {} does not fit in F{}.{} ({} columns): it takes {} as \"{}\"", variable,
                     trim(given), width, digits, width, candidates.front().size(),
                     candidates.front()));
}

std::string punch_integer(const std::string& given, int width, const std::string& variable) {
  const std::string text = trim(given);
  std::size_t i = 0;
  bool negative = false;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
  if (i == text.size() || text.find_first_not_of("0123456789", i) != std::string::npos)
    refuse(fmt::format("{} = \"{}\" is not an integer", variable, fio::printable(given)));
  std::string digits = text.substr(i);
  digits = digits.substr(std::min(digits.find_first_not_of('0'), digits.size() - 1));
  long long value = 0;
  std::from_chars(digits.data(), digits.data() + digits.size(), value);  // saturates below
  if (digits.size() > 10 || value > INT_MAX)
    refuse(fmt::format("{} = {} is beyond the range of an INTEGER", variable, text));
  const std::string punched = (negative && value != 0 ? "-" : "") + digits;
  if (punched.size() > static_cast<std::size_t>(width)) {
    const long long most = 1;
    long long top = most;
    for (int k = 0; k < width; ++k) top *= 10;
    refuse(fmt::format("{} = {} does not fit in I{} ({} columns), which holds {} to {}", variable,
                       punched, width, width, -(top / 10 - 1), top - 1));
  }
  return punched;
}

}  // namespace solwave::tools
