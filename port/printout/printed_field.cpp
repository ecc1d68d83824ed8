// One printed field read as a number: the program's Iw and Fw.d fields of
// either runtime (printed_field.hpp), and a CSV table's fields.
#include "printout/printed_field.hpp"

#include <charconv>
#include <cstdint>
#include <limits>

#include "printout/plain_field.hpp"

namespace solwave::printout {

namespace {

std::string_view trim(std::string_view text) {
  std::size_t first = text.find_first_not_of(' ');
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(' ') - first + 1);
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// F10.5 as both runtimes print nearly every value: the common shape,
// checked as plain_field.hpp checks it (one definition of it), and its
// number, read a column at a time.
inline bool fixed_f10_5(const char* f, double* number) {
  if (!plain_f10_5(f)) return false;
  if (number) {
    int i = 0;
    while (i < 4 && f[i] == ' ') ++i;
    const bool negative = i < 4 && f[i] == '-';
    i += negative;
    std::uint32_t whole = 0, fraction = 0;
    for (; i < 4; ++i) whole = whole * 10 + static_cast<unsigned>(f[i] - '0');
    for (i = 5; i < 10; ++i) fraction = fraction * 10 + static_cast<unsigned>(f[i] - '0');
    // An integer below 10^9 over 10^5, both exact: one correctly rounded
    // division, the nearest double to the decimal, as from_chars gives.
    const double magnitude = static_cast<double>(whole * 100000u + fraction) / 1e5;
    *number = negative ? -magnitude : magnitude;  // "-0.00000" is -0.0
  }
  return true;
}

// One field as printed by Iw or Fw.d; nullopt when it is no number of
// either runtime's spelling. With number null the number itself is not
// converted (the kind is still told), for checking a table fast.
}  // namespace

std::optional<Value::Kind> classify(std::string_view field, double* number) {
  if (field.size() == 10 && fixed_f10_5(field.data(), number)) return Value::number;
  std::string_view t = trim(field);
  if (t.empty()) return std::nullopt;
  if (t.front() == '*') {
    // X3.9-1978 13.5.9: a value that does not fit fills the field with
    // asterisks; only a whole field of them is an overflow.
    if (t.size() != field.size() || t.find_first_not_of('*') != std::string_view::npos)
      return std::nullopt;
    if (number) *number = kNaN;
    return Value::overflow;
  }
  bool negative = false;
  std::string_view body = t;
  if (body.front() == '-' || body.front() == '+') {
    negative = body.front() == '-';
    body.remove_prefix(1);
  }
  if (body.empty()) return std::nullopt;
  if (body.front() > '9') {
    if (body == "NaN" || body == "nan") {
      if (number) *number = kNaN;
      return Value::nan;
    }
    if (body == "Infinity" || body == "Inf" || body == "inf") {
      if (number) *number = negative ? -kInf : kInf;
      return Value::infinity;
    }
    return std::nullopt;
  }
  // digits [. digits]: Iw prints no point, Fw.d always one, libf2c with no
  // digit before it.
  bool digit = false, point = false;
  std::uint64_t mantissa = 0;
  int digits = 0, decimals = 0;
  for (char c : body) {
    if (c >= '0' && c <= '9') {
      digit = true;
      mantissa = mantissa * 10 + static_cast<unsigned>(c - '0');
      ++digits;
      decimals += point;
    } else if (c == '.' && !point) {
      point = true;
    } else {
      return std::nullopt;
    }
  }
  if (!digit) return std::nullopt;
  if (number && digits <= 15) {
    // Both exact in a double (below 2^53, 10^15), so one correctly
    // rounded division gives the nearest double, as from_chars does.
    static constexpr double kPowers[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                         1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
    const double magnitude = static_cast<double>(mantissa) / kPowers[decimals];
    *number = negative ? -magnitude : magnitude;
  } else if (number) {
    double magnitude = 0;
    auto [end, error] = std::from_chars(body.data(), body.data() + body.size(), magnitude);
    if (error != std::errc() || end != body.data() + body.size()) return std::nullopt;
    *number = negative ? -magnitude : magnitude;  // "-0.00000" is -0.0
  }
  return Value::number;
}

std::optional<Value> parse_value(std::string_view field) {
  Value value;
  const std::optional<Value::Kind> kind = classify(field, &value.value);
  if (!kind) return std::nullopt;
  value.kind = *kind;
  value.text = std::string(field);
  return value;
}

Value absent_value(std::string text) {
  Value value;
  value.kind = Value::absent;
  value.value = kNaN;
  value.text = std::move(text);
  return value;
}

// A CSV field of `run --format csv`: fmt's shortest decimal of a REAL, or
// its "nan", "-nan", "inf", "-inf".
std::optional<Value> csv_value(std::string_view field) {
  Value value;
  value.text = std::string(field);
  std::string_view body = field;
  const bool negative = !body.empty() && body.front() == '-';
  if (negative) body.remove_prefix(1);
  if (body == "nan") {
    value.kind = Value::nan;
    value.value = kNaN;
    return value;
  }
  if (body == "inf") {
    value.kind = Value::infinity;
    value.value = negative ? -kInf : kInf;
    return value;
  }
  if (body.empty() || !((body.front() >= '0' && body.front() <= '9') || body.front() == '.'))
    return std::nullopt;
  double number = 0;
  auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), number);
  if (error != std::errc() || end != field.data() + field.size()) return std::nullopt;
  value.value = number;
  return value;
}

std::optional<long> csv_whole(std::string_view field) {
  long number = 0;
  auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), number);
  if (error != std::errc() || end != field.data() + field.size() || field.empty()) return {};
  return number;
}

std::optional<Value> parse_field(std::string_view field) { return parse_value(field); }

}  // namespace solwave::printout
