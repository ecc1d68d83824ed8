// Reading a printout back. The records are the ones legacy/solwave.f writes:
//
//   2000 FORMAT(1H1)                   "1", before each string's runs
//   2001 FORMAT(5X,'N= ',I3,5X,'TENSION FORMULA= ',I1,/,5X,'MASS= ',F5.3,
//        5X,'T0= ',F4.1,5X,'ALPHA= ',F6.3,/,5X,'G= ',F4.1,5X,'EPS= ',F4.2,/
//        ,5X,'DT= ',F7.5,5X,'DX= ',F5.3)   four lines, fields at fixed columns
//   2004 FORMAT(' VELOCITIES= ',6F5.0)      twice a run; 6 a line by reversion
//   2002 FORMAT(' TIMESTEP= ',I5)
//   2003 FORMAT(10F10.5)                    Y(1..N), 10 a line; N <= 0: one
//                                           empty record
//
// Every field is cut out by its columns, never by blanks: a field too
// narrow for its value is all asterisks and touches its neighbours
// ("**********3049.10742"). A field is read as either runtime spells it:
// gfortran "0.50000", "-0.00000", "NaN", "Infinity", "Inf"; libf2c
// ".50000", "nan", "-nan", "inf", "-inf". Lines "# ..." (the core's
// --energy lines) are passed over; a "\r" before the line end is dropped.
#include "printout/printout_reader.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <optional>

namespace solwave::printout {

PrintoutError::PrintoutError(const std::string& name, int line, const std::string& message)
    : std::runtime_error(fmt::format("{}:{}: error: {}", name, line, message)), line_(line) {}

namespace {

std::string_view trim(std::string_view text) {
  std::size_t first = text.find_first_not_of(' ');
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(' ') - first + 1);
}

// One field as printed by Iw or Fw.d; nullopt when it is no number of
// either runtime's spelling.
std::optional<Value> parse_value(std::string_view field) {
  Value value;
  value.text = std::string(field);
  std::string_view t = trim(field);
  if (t.empty()) return std::nullopt;
  if (t.find_first_not_of('*') == std::string_view::npos) {
    // X3.9-1978 13.5.9: a value that does not fit fills the field with
    // asterisks; only a whole field of them is an overflow.
    if (t.size() != field.size()) return std::nullopt;
    value.kind = Value::overflow;
    value.value = std::numeric_limits<double>::quiet_NaN();
    return value;
  }
  bool negative = false;
  std::string_view body = t;
  if (body.front() == '-' || body.front() == '+') {
    negative = body.front() == '-';
    body.remove_prefix(1);
  }
  if (body == "NaN" || body == "nan") {
    value.kind = Value::nan;
    value.value = std::numeric_limits<double>::quiet_NaN();
    return value;
  }
  if (body == "Infinity" || body == "Inf" || body == "inf") {
    value.kind = Value::infinity;
    value.value = negative ? -std::numeric_limits<double>::infinity()
                           : std::numeric_limits<double>::infinity();
    return value;
  }
  // digits [. digits]: Iw prints no point, Fw.d always one, libf2c with no
  // digit before it.
  bool digit = false, point = false;
  for (char c : body) {
    if (c >= '0' && c <= '9') {
      digit = true;
    } else if (c == '.' && !point) {
      point = true;
    } else {
      return std::nullopt;
    }
  }
  if (!digit) return std::nullopt;
  double magnitude = 0;
  auto [end, error] = std::from_chars(body.data(), body.data() + body.size(), magnitude);
  if (error != std::errc() || end != body.data() + body.size()) return std::nullopt;
  value.value = negative ? -magnitude : magnitude;  // "-0.00000" is -0.0
  return value;
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& name) : name_(name) {
    while (!text.empty()) {
      std::size_t end = text.find('\n');
      std::string_view line = text.substr(0, end);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      lines_.push_back(line);
      if (end == std::string_view::npos) break;
      text.remove_prefix(end + 1);
    }
  }

  Printout parse() {
    Printout printout;
    bool new_page = false;
    while (skip_comments()) {
      std::string_view line = lines_[next_];
      if (line == "1") {  // PRINT 2000
        new_page = true;
        ++next_;
      } else if (starts_with(line, "     N=")) {
        printout.runs.push_back(parse_run(new_page));
        new_page = false;
      } else {
        fail(next_, fmt::format("\"{}\" is not a record of the printout: a run begins with "
                                "\"     N= \" (FORMAT 2001), a page with \"1\" (FORMAT 2000)",
                                shorten(line)));
      }
    }
    if (printout.runs.empty())
      throw PrintoutError(name_, static_cast<int>(lines_.size()),
                          "no run in it: not a printout of the program");
    return printout;
  }

 private:
  static bool starts_with(std::string_view line, std::string_view prefix) {
    return line.substr(0, prefix.size()) == prefix;
  }

  static std::string shorten(std::string_view line) {
    return line.size() > 40 ? std::string(line.substr(0, 40)) + "..." : std::string(line);
  }

  [[noreturn]] void fail(std::size_t index, const std::string& message) const {
    throw PrintoutError(name_, static_cast<int>(index) + 1, message);
  }

  // Passes over "# ..." lines; false at the end of the printout.
  bool skip_comments() {
    while (next_ < lines_.size() && starts_with(lines_[next_], "#")) ++next_;
    return next_ < lines_.size();
  }

  std::string_view take_line(std::string_view what) {
    if (!skip_comments())
      throw PrintoutError(name_, static_cast<int>(lines_.size()),
                          fmt::format("the printout ends where {} should be", what));
    return lines_[next_++];
  }

  // A literal of a FORMAT at its columns (0-based first).
  void expect(std::string_view line, std::size_t first, std::string_view literal,
              std::size_t index) const {
    if (first > line.size() || line.substr(first, literal.size()) != literal)
      fail(index, fmt::format("expected \"{}\" in columns {}-{} of \"{}\"", literal, first + 1,
                              first + literal.size(), shorten(line)));
  }

  Value field(std::string_view line, std::size_t first, std::size_t width, std::string_view item,
              std::size_t index) const {
    std::string_view text = first < line.size() ? line.substr(first, width) : std::string_view();
    std::optional<Value> value;
    if (text.size() == width) value = parse_value(text);
    if (!value)
      fail(index, fmt::format("{} in columns {}-{} is \"{}\", not a number as printed", item,
                              first + 1, first + width, text));
    return *value;
  }

  Run parse_run(bool new_page) {
    Run run;
    run.new_page = new_page;
    run.line = static_cast<int>(next_) + 1;
    // 5X,'N= ',I3,5X,'TENSION FORMULA= ',I1
    std::size_t index = next_;
    std::string_view line = take_line("the N= line");
    expect(line, 0, "     N= ", index);
    run.n = field(line, 8, 3, "N (I3)", index);
    expect(line, 11, "     TENSION FORMULA= ", index);
    run.tension_formula = field(line, 33, 1, "TENSION FORMULA (I1)", index);
    end_of_record(line, 34, index);
    // 5X,'MASS= ',F5.3,5X,'T0= ',F4.1,5X,'ALPHA= ',F6.3
    index = next_;
    line = take_line("the MASS= line of FORMAT 2001");
    expect(line, 0, "     MASS= ", index);
    run.mass = field(line, 11, 5, "MASS (F5.3)", index);
    expect(line, 16, "     T0= ", index);
    run.t0 = field(line, 25, 4, "T0 (F4.1)", index);
    expect(line, 29, "     ALPHA= ", index);
    run.alpha = field(line, 41, 6, "ALPHA (F6.3)", index);
    end_of_record(line, 47, index);
    // 5X,'G= ',F4.1,5X,'EPS= ',F4.2
    index = next_;
    line = take_line("the G= line of FORMAT 2001");
    expect(line, 0, "     G= ", index);
    run.g = field(line, 8, 4, "G (F4.1)", index);
    expect(line, 12, "     EPS= ", index);
    run.eps = field(line, 22, 4, "EPS (F4.2)", index);
    end_of_record(line, 26, index);
    // 5X,'DT= ',F7.5,5X,'DX= ',F5.3
    index = next_;
    line = take_line("the DT= line of FORMAT 2001");
    expect(line, 0, "     DT= ", index);
    run.dt = field(line, 9, 7, "DT (F7.5)", index);
    expect(line, 16, "     DX= ", index);
    run.dx = field(line, 25, 5, "DX (F5.3)", index);
    end_of_record(line, 30, index);

    // Two PRINT 2004 statements, each at least one record.
    int velocity_records = 0;
    while (skip_comments() && starts_with(lines_[next_], " VELOCITIES=")) {
      parse_velocities(lines_[next_], next_, run.velocities);
      ++next_;
      ++velocity_records;
    }
    if (velocity_records < 2)
      fail(next_ < lines_.size() ? next_ : lines_.size() - 1,
           "a run prints at least two \" VELOCITIES= \" records (FORMAT 2004, twice)");

    while (skip_comments() && starts_with(lines_[next_], " TIMESTEP="))
      run.tables.push_back(parse_table());
    if (run.tables.empty())
      fail(next_ < lines_.size() ? next_ : lines_.size() - 1,
           "a run prints at least its \" TIMESTEP=     0\" table");
    return run;
  }

  void end_of_record(std::string_view line, std::size_t length, std::size_t index) const {
    if (line.size() != length)
      fail(index, fmt::format("the record is {} columns long; FORMAT 2001 prints {}", line.size(),
                              length));
  }

  // ' VELOCITIES= ',6F5.0: an empty list prints the literal alone (a
  // trailing blank lost to an editor is forgiven).
  void parse_velocities(std::string_view line, std::size_t index,
                        std::vector<Value>& velocities) const {
    constexpr std::size_t literal = 13, width = 5;
    if (line.size() <= literal) {
      if (line != " VELOCITIES= " && line != " VELOCITIES=")
        fail(index, "expected \" VELOCITIES= \" (FORMAT 2004)");
      return;
    }
    expect(line, 0, " VELOCITIES= ", index);
    std::size_t items = (line.size() - literal) / width;
    if ((line.size() - literal) % width != 0 || items > 6)
      fail(index, fmt::format("a VELOCITIES record holds up to 6 F5.0 fields after column 13; "
                              "this one is {} columns long",
                              line.size()));
    for (std::size_t i = 0; i < items; ++i)
      velocities.push_back(
          field(line, literal + i * width, width, fmt::format("velocity {} (F5.0)", i + 1), index));
  }

  // ' TIMESTEP= ',I5 then 10F10.5 records until the next record of another
  // kind. A full record of ten may be followed by more; a shorter one ends
  // the table. N <= 0 prints a single empty record.
  Table parse_table() {
    Table table;
    std::size_t index = next_;
    table.line = static_cast<int>(index) + 1;
    std::string_view line = lines_[next_++];
    expect(line, 0, " TIMESTEP= ", index);
    end_of_record(line, 16, index);
    Value k = field(line, 11, 5, "the timestep (I5)", index);
    // K above 99999 prints "*****": -1, as the printout no longer says.
    table.timestep = k.kind == Value::number ? static_cast<int>(k.value) : -1;
    if (k.kind == Value::number && k.text.find('.') != std::string::npos)
      fail(index, "the timestep (I5) has a decimal point");

    if (!skip_comments()) fail(lines_.size() - 1, "the printout ends before the TIMESTEP's table");
    if (lines_[next_].empty()) {  // PRINT 2003 with an empty list
      ++next_;
      return table;
    }
    for (;;) {
      index = next_;
      line = lines_[next_];
      if (line.empty() || line.size() > 100 || line.size() % 10 != 0 || line == "1" ||
          starts_with(line, " TIMESTEP=") || starts_with(line, "     N="))
        fail(index,
             fmt::format("expected a record of 10F10.5 (FORMAT 2003), got \"{}\"", shorten(line)));
      for (std::size_t first = 0; first < line.size(); first += 10)
        table.y.push_back(
            field(line, first, 10, fmt::format("Y({}) (F10.5)", table.y.size() + 1), index));
      ++next_;
      if (line.size() < 100 || !skip_comments()) break;
      std::string_view following = lines_[next_];
      if (following.empty() || following == "1" || starts_with(following, " TIMESTEP=") ||
          starts_with(following, "     N="))
        break;
    }
    return table;
  }

  const std::string& name_;
  std::vector<std::string_view> lines_;
  std::size_t next_ = 0;
};

}  // namespace

Printout read_printout(std::string_view text, const std::string& name) {
  return Parser(text, name).parse();
}

}  // namespace solwave::printout
