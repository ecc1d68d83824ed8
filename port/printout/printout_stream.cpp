// Reading a printout one record at a time (printout_stream.hpp). The records
// are the ones legacy/solwave.f writes:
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
#include "printout/printout_stream.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <vector>

#include "fortran_io/deck_error.hpp"
#include "printout/plain_field.hpp"
#include "printout/printed_field.hpp"
#include "program/facts.hpp"

namespace solwave::printout {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string_view trim(std::string_view text) {
  std::size_t first = text.find_first_not_of(' ');
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(' ') - first + 1);
}

bool starts_with(std::string_view line, std::string_view prefix) {
  return line.substr(0, prefix.size()) == prefix;
}

// A line as a message quotes it: printable, and cut after 40 columns.
std::string shorten(std::string_view line) {
  return line.size() > 40 ? fio::printable(line.substr(0, 40)) + "..." : fio::printable(line);
}

}  // namespace

class PrintoutStream::Impl {
 public:
  Impl(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}

  Item next() {
    table_ready_ = false;
    if (finished_) return Item::end;
    if (!detected_) detect();
    return source_ == Source::csv ? next_csv() : next_printed();
  }

  const Run& run() const { return run_; }
  int run_number() const { return run_number_; }
  Source source() const { return source_; }
  const std::string& name() const { return name_; }

  const Table& table() const {
    if (!table_ready_) {
      table_.y.clear();
      table_.y.reserve(values());
      for (std::size_t i = 0; i < values(); ++i) table_.y.push_back(value(i));
      table_ready_ = true;
    }
    return table_;
  }

  std::size_t values() const { return csv_ ? csv_values_.size() : fields_.size() / 10; }

  std::string_view field(std::size_t i) const {
    if (csv_) return csv_values_[i].text;
    return std::string_view(fields_).substr(i * 10, 10);
  }

  std::string_view fields() const { return csv_ ? std::string_view() : std::string_view(fields_); }

  Value::Kind number(std::size_t i, double& x) const {
    if (csv_) {
      x = csv_values_[i].value;
      return csv_values_[i].kind;
    }
    const std::string_view text = field(i);
    if (text.front() == '?') {
      x = kNaN;
      return Value::absent;
    }
    return *classify(text, &x);
  }

  Value value(std::size_t i) const {
    if (csv_) return csv_values_[i];
    const std::string_view text = field(i);
    if (text.front() == '?') return absent_value(std::string(text));
    Value v;
    v.kind = *classify(text, &v.value);
    v.text = std::string(text);
    return v;
  }

 private:
  // --- lines ---------------------------------------------------------------

  [[noreturn]] void fail(int line, const std::string& message) const {
    throw PrintoutError(name_, line, message);
  }

  // The next line of the input into line_, without its '\n' and a final
  // '\r'; false at the end. A line longer than a record can be ends the
  // read here, before more of it is read.
  bool read_line() {
    line_.clear();
    line_cut_ = true;  // until its '\n' is read
    bool any = false;
    for (;;) {
      if (next_ == end_ && !fill()) {
        if (!any) return false;
        break;
      }
      any = true;
      const char* start = buffer_.data() + next_;
      const std::size_t available = end_ - next_;
      const void* newline = std::memchr(start, '\n', available);
      const std::size_t take =
          newline ? static_cast<std::size_t>(static_cast<const char*>(newline) - start) : available;
      if (line_.size() + take > kMaxRecordLength + 1) {  // +1: a '\r' before the '\n'
        ++line_number_;
        fail(line_number_,
             fmt::format("a line longer than {} columns: a printout record is at most {} (a "
                         "carriage column and 132 print positions); not a printout",
                         kMaxRecordLength, kMaxRecordLength));
      }
      line_.append(start, take);
      next_ += take;
      if (newline) {
        ++next_;
        line_cut_ = false;
        break;
      }
    }
    ++line_number_;
    if (!line_.empty() && line_.back() == '\r') line_.pop_back();
    if (line_.size() > kMaxRecordLength)
      fail(line_number_, fmt::format("a line of {} columns: a printout record is at most {}",
                                     line_.size(), kMaxRecordLength));
    return true;
  }

  bool fill() {
    if (in_eof_) return false;
    std::streambuf* buffer = in_.rdbuf();
    if (!buffer || buffer->sgetc() == std::char_traits<char>::eof()) {
      in_eof_ = true;
      return false;
    }
    std::streamsize available = buffer->in_avail();
    if (available <= 0) available = 1;
    const std::streamsize n =
        buffer->sgetn(buffer_.data(), std::min<std::streamsize>(available, buffer_.size()));
    next_ = 0;
    end_ = static_cast<std::size_t>(std::max<std::streamsize>(n, 0));
    if (end_ == 0) in_eof_ = true;
    return end_ > 0;
  }

  // --- records ---------------------------------------------------------------

  // The next record of the printout (a "# " line passed over) in record_,
  // kept until consume(); false at the end.
  bool peek() {
    if (have_record_) return true;
    while (read_line()) {
      if (source_ == Source::carriage) {
        if (line_.find('\r') != std::string::npos)
          fail(line_number_,
               "a line printed over another (a '\\r' in the line: carriage control '+'): the "
               "program prints no such record");
        if (starts_with(line_, " energy run=")) continue;  // "# energy", its '#' the carriage's
        record_.clear();
        if (line_.empty()) {
          // an empty record (N <= 0's table) prints an empty line
        } else if (line_.front() == '\f') {
          record_ = '1';  // a new page: column 1 was '1'
          record_.append(line_, 1);
        } else {
          record_ = ' ';
          record_.append(line_);
        }
        if (record_.size() > kMaxRecordLength)
          fail(line_number_, fmt::format("a line of {} columns: a printout record is at most {}",
                                         record_.size(), kMaxRecordLength));
      } else {
        if (starts_with(line_, "#")) continue;
        record_.swap(line_);
      }
      record_line_ = line_number_;
      record_cut_ = line_cut_;
      have_record_ = true;
      return true;
    }
    return false;
  }

  // A record the input ends inside, with no line end after it: the
  // printout was cut there (a run killed, a full disk), not damaged.
  [[noreturn]] void fail_cut(std::string_view what) const {
    fail(record_line_, fmt::format("the printout is cut: it ends inside {} (line {}, \"{}\", "
                                   "has no line end)",
                                   what, record_line_, shorten(record_)));
  }

  void consume() { have_record_ = false; }

  void detect() {
    detected_ = true;
    // The first line tells: a CSV header, a form feed or a record whose
    // column 1 is gone (carriage control), or else the program's records.
    source_ = Source::printout;
    if (!read_line()) fail(0, "no run in it: not a printout of the program");
    if (starts_with(line_, "run,timestep,t,particle,x,y,v")) {
      source_ = Source::csv;
      csv_ = true;
      csv_columns_ = static_cast<std::size_t>(std::count(line_.begin(), line_.end(), ',')) + 1;
      if (line_.size() > 29 && line_[29] != ',')
        fail(line_number_, "the CSV header is not run,timestep,t,particle,x,y,v");
      csv_energy_ = line_ == "run,timestep,t,particle,x,y,v,energy";
      return;
    }
    if (starts_with(line_, "\f") || starts_with(line_, "    N= ")) source_ = Source::carriage;
    // The line is read: take it again as the first record.
    std::string first = line_;
    if (source_ == Source::carriage) {
      record_ = first.front() == '\f' ? "1" + first.substr(1) : " " + first;
      if (record_.size() > kMaxRecordLength)
        fail(line_number_, fmt::format("a line of {} columns: a printout record is at most {}",
                                       record_.size(), kMaxRecordLength));
    } else if (starts_with(first, "#")) {
      return;  // a comment first: peek reads on
    } else {
      record_ = first;
    }
    record_line_ = line_number_;
    have_record_ = true;
  }

  // --- the program's records -------------------------------------------------

  void expect(std::string_view line, std::size_t first, std::string_view literal) const {
    if (first > line.size() || line.substr(first, literal.size()) != literal)
      fail(record_line_, fmt::format("expected \"{}\" in columns {}-{} of \"{}\"", literal,
                                     first + 1, first + literal.size(), shorten(line)));
  }

  Value field_at(std::string_view line, std::size_t first, std::size_t width,
                 std::string_view item) const {
    std::string_view text = first < line.size() ? line.substr(first, width) : std::string_view();
    std::optional<Value> value;
    if (text.size() == width) value = parse_value(text);
    if (!value)
      fail(record_line_, fmt::format("{} in columns {}-{} is \"{}\", not a number as printed", item,
                                     first + 1, first + width, fio::printable(text)));
    return *value;
  }

  // A field of FORMAT 2001: its literal, then its value.
  Value header_field(std::string_view line, const program::HeaderField& field) const {
    expect(line, field.literal_column, field.literal);
    return field_at(line, field.column(), field.width, field.name);
  }

  void end_of_record(std::string_view line, std::size_t length) const {
    if (line.size() != length)
      fail(record_line_, fmt::format("the record is {} columns long; FORMAT 2001 prints {}",
                                     line.size(), length));
  }

  // The next record of the run's header, or an error naming what is missing.
  const std::string& header_record(std::string_view what) {
    if (!peek()) fail(line_number_, fmt::format("the printout ends where {} should be", what));
    if (record_cut_) fail_cut(what);
    consume();
    return record_;
  }

  Item next_printed() {
    if (in_run_) {
      if (peek() && starts_with(record_, " TIMESTEP=")) {
        read_table();
        return Item::table;
      }
      if (tables_in_run_ == 0 && have_record_ && record_cut_) fail_cut("its first table");
      if (tables_in_run_ == 0)
        fail(have_record_ ? record_line_ : std::max(line_number_, 1),
             "a run prints at least its \" TIMESTEP=     0\" table");
      in_run_ = false;
    }
    bool new_page = false;
    while (peek()) {
      if (record_ == "1") {  // PRINT 2000
        new_page = true;
        consume();
      } else if (starts_with(record_, "     N=")) {
        read_header(new_page);
        return Item::run;
      } else if (record_cut_) {
        fail_cut("a record");
      } else {
        fail(record_line_,
             fmt::format("\"{}\" is not a record of the printout: a run begins with "
                         "\"     N= \" (FORMAT 2001), a page with \"1\" (FORMAT 2000)",
                         shorten(record_)));
      }
    }
    if (run_number_ == 0) fail(line_number_, "no run in it: not a printout of the program");
    finished_ = true;
    return Item::end;
  }

  void read_header(bool new_page) {
    run_ = Run();
    run_.new_page = new_page;
    run_.line = record_line_;
    // FORMAT 2001's four records, each field at its columns
    // (program/facts.hpp). 5X,'N= ',I3,5X,'TENSION FORMULA= ',I1
    namespace p = program;
    std::string line = header_record("the N= line");
    run_.n = header_field(line, p::kHeaderN);
    run_.tension_formula = header_field(line, p::kHeaderTension);
    end_of_record(line, p::kHeaderTension.end());
    if (run_.n.kind == Value::number && run_.n.text.find('.') != std::string::npos)
      fail(record_line_, "N (I3) has a decimal point");
    // 5X,'MASS= ',F5.3,5X,'T0= ',F4.1,5X,'ALPHA= ',F6.3
    line = header_record("the MASS= line of FORMAT 2001");
    run_.mass = header_field(line, p::kHeaderMass);
    run_.t0 = header_field(line, p::kHeaderT0);
    run_.alpha = header_field(line, p::kHeaderAlpha);
    end_of_record(line, p::kHeaderAlpha.end());
    // 5X,'G= ',F4.1,5X,'EPS= ',F4.2
    line = header_record("the G= line of FORMAT 2001");
    run_.g = header_field(line, p::kHeaderG);
    run_.eps = header_field(line, p::kHeaderEps);
    end_of_record(line, p::kHeaderEps.end());
    // 5X,'DT= ',F7.5,5X,'DX= ',F5.3
    line = header_record("the DT= line of FORMAT 2001");
    run_.dt = header_field(line, p::kHeaderDt);
    run_.dx = header_field(line, p::kHeaderDx);
    end_of_record(line, p::kHeaderDx.end());

    // Two PRINT 2004 statements, each at least one record: V(2..JV) and
    // V(JV2..100), JV at most N.
    int velocity_records = 0;
    while (peek() && starts_with(record_, " VELOCITIES=")) {
      if (record_cut_) fail_cut("a \" VELOCITIES=\" record");
      parse_velocities(record_);
      consume();
      ++velocity_records;
      if (run_.velocities.size() > kMaxValues + 100)
        fail(record_line_, "more VELOCITIES than a deck can give (N is at most 99999)");
    }
    if (velocity_records < 2 && have_record_ && record_cut_) fail_cut("a \" VELOCITIES=\" record");
    if (velocity_records < 2)
      fail(have_record_ ? record_line_ : std::max(line_number_, 1),
           "a run prints at least two \" VELOCITIES= \" records (FORMAT 2004, twice)");

    // How many values each table holds: max(N, 0); N printed "***" (1000
    // or more, or -100 or less) is fixed by the run's first table.
    expected_known_ = run_.n.kind == Value::number;
    expected_ = expected_known_ ? static_cast<std::size_t>(std::max(run_.n.value, 0.0)) : 0;
    ++run_number_;
    in_run_ = true;
    tables_in_run_ = 0;
  }

  // ' VELOCITIES= ',6F5.0: an empty list prints the literal alone (a
  // trailing blank lost to an editor is forgiven).
  void parse_velocities(std::string_view line) {
    constexpr std::size_t literal = program::kVelocitiesLiteral.size(),
                          width = program::kVelocityWidth;
    if (line.size() <= literal) {
      if (line != " VELOCITIES= " && line != " VELOCITIES=")
        fail(record_line_, "expected \" VELOCITIES= \" (FORMAT 2004)");
      return;
    }
    expect(line, 0, " VELOCITIES= ");
    std::size_t items = (line.size() - literal) / width;
    if ((line.size() - literal) % width != 0 || items > program::kVelocitiesPerRecord)
      fail(record_line_,
           fmt::format("a VELOCITIES record holds up to 6 F5.0 fields after column 13; "
                       "this one is {} columns long",
                       line.size()));
    for (std::size_t i = 0; i < items; ++i)
      run_.velocities.push_back(
          field_at(line, literal + i * width, width, fmt::format("velocity {} (F5.0)", i + 1)));
  }

  static bool other_record(std::string_view line) {
    return line == "1" || starts_with(line, " TIMESTEP=") || starts_with(line, "     N=");
  }

  // A record of 10F10.5 appended to fields_, each field checked.
  void take_values(std::string_view line) {
    const bool carriage = source_ == Source::carriage;
    for (std::size_t first = 0; first < line.size(); first += 10) {
      std::string_view text = line.substr(first, 10);
      if (carriage && first == 0 && text[0] == ' ') {
        // A line printer took column 1 as carriage control and did not
        // print it. A blank in column 2 means column 1 was blank too (the
        // fields are right-justified); all asterisks, that it was one.
        // A digit in column 2 leaves column 1 unknown: a blank, a sign, or
        // a digit from 2 to 9 (a '1' would have been a new page).
        const std::string_view rest = text.substr(1);
        if (rest.find_first_not_of('*') == std::string_view::npos) {
          plain_ = false;
          fields_.append(10, '*');
          continue;
        }
        if (rest[0] >= '0' && rest[0] <= '9' && classify(rest, nullptr) == Value::number) {
          plain_ = false;
          fields_ += '?';
          fields_.append(rest);
          continue;
        }
      }
      if (text.size() == 10 && plain_f10_5(text.data())) {
        fields_.append(text);
        continue;
      }
      plain_ = false;
      if (!classify(text, nullptr))
        fail(record_line_,
             fmt::format("Y({}) (F10.5) in columns {}-{} is \"{}\", not a number "
                         "as printed",
                         fields_.size() / 10 + 1, first + 1, first + 10, fio::printable(text)));
      fields_.append(text);
    }
  }

  // Whole records of ten plain fields (plain_field.hpp), taken straight
  // from the input buffer while they last: what the loop of read_table
  // does with such a record, without copying it through line_ and record_
  // and reading each field by classify. Any other record, one cut by the
  // end of the buffer, or one the loop would refuse (beyond the limit,
  // after a short record) is left to that loop.
  void take_plain_records(std::size_t limit, int& last_line) {
    constexpr std::size_t kRecord = 100;
    if (have_record_ || fields_.size() % kRecord != 0) return;
    while (end_ - next_ > kRecord) {
      const char* line = buffer_.data() + next_;
      if (line[kRecord] != '\n' || fields_.size() / 10 + 10 > limit) return;
      if (!plain_record(line)) return;
      fields_.append(line, kRecord);
      next_ += kRecord + 1;
      record_line_ = last_line = ++line_number_;
    }
  }

  std::string timestep_place() const {
    return table_.timestep_printed ? fmt::format("timestep {}", table_.timestep)
                                   : std::string("timestep *****");
  }

  // ' TIMESTEP= ',I5 then the 10F10.5 records of Y(1..N): as many values
  // as N, ten a record (the last record shorter); N <= 0 prints a single
  // empty record.
  void read_table() {
    if (record_cut_ && record_.size() != program::kTimestepLiteral.size() + program::kTimestepWidth)
      fail_cut("its \" TIMESTEP=\" record");
    consume();
    const std::string line = record_;
    table_ = Table();
    table_.line = record_line_;
    fields_.clear();
    plain_ = true;
    constexpr std::size_t k_column = program::kTimestepLiteral.size();
    expect(line, 0, program::kTimestepLiteral);
    end_of_record(line, k_column + program::kTimestepWidth);
    const Value k = field_at(line, k_column, program::kTimestepWidth, "the timestep (I5)");
    if (k.kind == Value::number && k.text.find('.') != std::string::npos)
      fail(record_line_, "the timestep (I5) has a decimal point");
    if (k.kind == Value::overflow) {
      table_.timestep = -1;  // K above 99999: the printout no longer says
      table_.timestep_printed = false;
    } else if (k.kind == Value::number) {
      table_.timestep = static_cast<int>(k.value);
    } else {
      fail(record_line_, "the timestep (I5) is not a whole number");
    }
    ++tables_in_run_;

    const std::size_t limit = expected_known_ ? expected_ : kMaxValues;
    int last_line = 0;
    if (source_ == Source::printout) take_plain_records(limit, last_line);
    if (fields_.empty()) {
      if (!peek()) {  // cut right after the TIMESTEP record
        table_.complete = false;
        finish_table();
        return;
      }
      if (record_.empty()) {  // PRINT 2003 with an empty list: N <= 0
        if (expected_known_ && expected_ > 0)
          fail(record_line_,
               fmt::format("an empty record where {} values of Y should be ({}, line {})",
                           expected_, timestep_place(), table_.line));
        consume();
        if (!expected_known_) {
          expected_known_ = true;
          expected_ = 0;
        }
        finish_table();
        return;
      }
      last_line = record_line_;
    }
    for (;;) {
      if (source_ == Source::printout) take_plain_records(limit, last_line);
      if (!peek() || record_.empty() || other_record(record_)) break;
      if (record_cut_ && (record_.size() % 10 != 0 || fields_.size() % 100 != 0) &&
          (fields_.size() % 100 != 0 || fields_.size() / 10 >= limit))
        fail_cut("a record");  // the next record after a table's last
      if (record_cut_ && record_.size() < 100 && record_.size() % 10 != 0) {
        // Cut inside a field: the whole fields before it are values, the
        // rest is lost, and the table is cut short. The cut field must be
        // one of the table's too: a record whose whole fields already end
        // the table is longer than its last record, and gives no values.
        record_.resize(record_.size() / 10 * 10);
        if (fields_.size() / 10 + record_.size() / 10 < limit) take_values(record_);
        last_line = record_line_;
        consume();
        table_.complete = false;
        finished_after_table_ = true;
        return;
      }
      if (record_.size() > 100 || record_.size() % 10 != 0)
        fail(record_line_, fmt::format("expected a record of 10F10.5 (FORMAT 2003), got \"{}\"",
                                       shorten(record_)));
      if (fields_.size() / 10 + record_.size() / 10 > limit)
        fail(record_line_,
             expected_known_
                 ? fmt::format("{} (line {}) has more than N = {} values: a \" TIMESTEP=\" "
                               "record lost, two tables run together?",
                               timestep_place(), table_.line, expected_)
                 : fmt::format("{} (line {}) has more than {} values, more than a deck's N "
                               "can be",
                               timestep_place(), table_.line, kMaxValues));
      if (fields_.size() % 100 != 0)
        fail(record_line_,
             fmt::format("{} (line {}): a record of Y after a short one: a table prints ten "
                         "values a record, only its last shorter",
                         timestep_place(), table_.line));
      take_values(record_);
      last_line = record_line_;
      consume();
    }
    const std::size_t count = fields_.size() / 10;
    const bool more = peek();
    if (!expected_known_) {
      // N printed "***": the first table tells N, which is 1000 or more.
      if (more && count < 1000)
        fail(table_.line,
             fmt::format("{} (line {}) has {} values, but N printed \"***\" is 1000 or more",
                         timestep_place(), table_.line, count));
      if (more) {
        expected_known_ = true;
        expected_ = count;
      } else {
        table_.complete = count >= 1000;
      }
    } else if (count != expected_) {
      if (more)
        fail(last_line,
             fmt::format("{} (line {}) has {} values where N = {}: a record of the table lost, "
                         "or the table cut short (its last line is {})",
                         timestep_place(), table_.line, count, expected_, last_line));
      table_.complete = false;  // the input ends inside this table
    }
    finish_table();
  }

  void finish_table() {
    if (!table_.complete) finished_after_table_ = true;
  }

  // --- CSV ---------------------------------------------------------------------

  struct Row {
    long run = 0, timestep = 0, particle = 0;
    Value t, x, y;
    int line = 0;
    std::optional<double> energy;  // the energy column, when the table has one
  };

  // The next data row, or false at the end; "#" lines passed over.
  bool next_row(Row& row) {
    for (;;) {
      if (!read_line()) return false;
      if (starts_with(line_, "#")) continue;
      break;
    }
    if (line_cut_) {
      // The input ends inside this row: it was cut there, and the row,
      // whatever it holds, is not read (a number cut short is another).
      csv_cut_line_ = line_number_;
      return false;
    }
    std::string_view rest = line_;
    std::string_view cells[8];
    std::size_t count = 0;
    for (;;) {
      const std::size_t comma = rest.find(',');
      if (count < 8) cells[count] = rest.substr(0, comma);
      ++count;
      if (comma == std::string_view::npos) break;
      rest.remove_prefix(comma + 1);
    }
    if (count != csv_columns_)
      fail(line_number_, fmt::format("a row of {} fields under a header of {}: \"{}\"", count,
                                     csv_columns_, shorten(line_)));
    const char* names[7] = {"run", "timestep", "t", "particle", "x", "y", "v"};
    std::optional<long> whole[3];
    const int whole_at[3] = {0, 1, 3};
    for (int i = 0; i < 3; ++i) {
      whole[i] = csv_whole(cells[whole_at[i]]);
      if (!whole[i] || *whole[i] < 0)
        fail(line_number_, fmt::format("{} is \"{}\", not a whole number of 0 or more",
                                       names[whole_at[i]], shorten(cells[whole_at[i]])));
    }
    std::optional<Value> reals[3];
    const int real_at[3] = {2, 4, 5};
    for (int i = 0; i < 3; ++i) {
      reals[i] = csv_value(cells[real_at[i]]);
      if (!reals[i])
        fail(line_number_, fmt::format("{} is \"{}\", not a number", names[real_at[i]],
                                       shorten(cells[real_at[i]])));
    }
    if (!csv_value(cells[6]))
      fail(line_number_, fmt::format("v is \"{}\", not a number", shorten(cells[6])));
    row = Row{*whole[0], *whole[1], *whole[2], *reals[0], *reals[1], *reals[2], line_number_, {}};
    if (csv_energy_) {
      const std::optional<Value> energy = csv_value(cells[7]);
      if (!energy)
        fail(line_number_, fmt::format("energy is \"{}\", not a number", shorten(cells[7])));
      row.energy = energy->value;
    }
    return true;
  }

  // Reads rows of one table: from pending_ on, while the run and timestep
  // stay the same and the particles count up from 0.
  void read_csv_table() {
    csv_values_.clear();
    table_ = Table();
    table_.timestep = static_cast<int>(std::min<long>(pending_.timestep, 99999999));
    table_.line = pending_.line;
    const long run = pending_.run, timestep = pending_.timestep;
    have_pending_ = false;
    Row row = pending_;
    for (;;) {
      if (row.particle != static_cast<long>(csv_values_.size()))
        fail(row.line, fmt::format("particle {} where particle {} of timestep {} should be",
                                   row.particle, csv_values_.size(), timestep));
      if (csv_values_.size() >= kMaxValues)
        fail(row.line, fmt::format("timestep {} has more than {} particles, more than a "
                                   "deck's N can be",
                                   timestep, kMaxValues));
      if (csv_values_.empty()) {
        csv_t_ = row.t;
        table_.energy = row.energy;
      }
      if (csv_values_.size() == 1) csv_x1_ = row.x;
      csv_values_.push_back(row.y);
      if (!next_row(row)) break;
      if (row.run != run || row.timestep != timestep || row.particle == 0) {
        pending_ = row;
        have_pending_ = true;
        break;
      }
    }
  }

  Item next_csv() {
    if (finished_after_table_) {
      finished_ = true;
      return Item::end;
    }
    if (!started_csv_) {
      started_csv_ = true;
      if (!next_row(pending_))
        fail(line_number_, csv_cut_line_ > 0 ? "the printout is cut: it ends inside its first row"
                                             : "no run in it: a CSV header and no rows");
      have_pending_ = true;
      if (pending_.run != 1)
        fail(pending_.line,
             fmt::format("the first row is of run {}; runs count from 1", pending_.run));
    }
    if (csv_table_waiting_) {  // the run's first table, read for its header
      csv_table_waiting_ = false;
      return Item::table;
    }
    if (!have_pending_) {
      if (csv_cut_line_ > 0)  // cut inside the first row of a table
        fail(csv_cut_line_, fmt::format("the printout is cut: it ends inside line {}, a row with "
                                        "no line end",
                                        csv_cut_line_));
      finished_ = true;
      return Item::end;
    }
    if (pending_.run != run_number_) {
      if (pending_.run != run_number_ + 1)
        fail(pending_.line, fmt::format("run {} after run {}", pending_.run, run_number_));
      start_csv_run();
      return Item::run;
    }
    read_csv_table();
    check_csv_count();
    return Item::table;
  }

  void check_csv_count() {
    if (csv_values_.size() == expected_) return;
    if (have_pending_)
      fail(table_.line, fmt::format("timestep {} (line {}) has {} particles where the run's "
                                    "first table has {}: a row lost?",
                                    table_.timestep, table_.line, csv_values_.size(), expected_));
    if (csv_values_.size() > expected_)
      fail(table_.line, fmt::format("timestep {} (line {}) has {} particles, more than the "
                                    "run's first table's {}",
                                    table_.timestep, table_.line, csv_values_.size(), expected_));
    table_.complete = false;
    finished_after_table_ = true;
  }

  void start_csv_run() {
    run_number_ = static_cast<int>(pending_.run);
    run_ = Run();
    run_.exact = true;
    run_.line = pending_.line;
    read_csv_table();  // its first table: N is its particle count
    expected_ = csv_values_.size();
    Value n;
    n.value = static_cast<double>(expected_);
    n.text = std::to_string(expected_);
    run_.n = n;
    run_.tension_formula = run_.mass = run_.t0 = run_.alpha = run_.g = run_.eps = absent_value();
    // DX: x of particle 1 (x = i*dx); DT: t/k at the run's first k > 0
    // (t = k*dt in the REAL, so t/k is dt within the rounding of t).
    run_.dx = expected_ >= 2 ? csv_x1_ : absent_value();
    run_.dt = absent_value();
    const Value t0 = csv_t_;
    const long k0 = table_.timestep;
    const Row* later = have_pending_ && pending_.run == run_number_ ? &pending_ : nullptr;
    const Value* t = k0 > 0 ? &t0 : later ? &later->t : nullptr;
    const long k = k0 > 0 ? k0 : later ? later->timestep : 0;
    if (t && k > 0 && t->kind == Value::number) {
      Value dt;
      dt.value = t->value / static_cast<double>(k);
      dt.text = fmt::format("{}", dt.value);
      run_.dt = dt;
    }
    csv_table_waiting_ = true;
  }

  std::istream& in_;
  std::string name_;
  std::array<char, 1 << 16> buffer_{};
  std::size_t next_ = 0, end_ = 0;
  bool in_eof_ = false;
  std::string line_;
  bool line_cut_ = false;  // line_ is the input's last, with no '\n'
  int line_number_ = 0;

  bool detected_ = false, finished_ = false, finished_after_table_ = false;
  Source source_ = Source::printout;
  bool csv_ = false;

  std::string record_;
  int record_line_ = 0;
  bool record_cut_ = false;
  bool have_record_ = false;

  Run run_;
  int run_number_ = 0;
  bool in_run_ = false;
  int tables_in_run_ = 0;
  bool expected_known_ = false;
  std::size_t expected_ = 0;

  mutable Table table_;
  mutable bool table_ready_ = false;
  std::string fields_;  // the table's values as printed, 10 columns each
  bool plain_ = false;  // every one of them plain_f10_5

  // CSV
  std::size_t csv_columns_ = 7;
  bool started_csv_ = false, have_pending_ = false, csv_table_waiting_ = false;
  Row pending_;
  std::vector<Value> csv_values_;
  int csv_cut_line_ = 0;
  bool csv_energy_ =
      false;  // an eighth column, energy (run --energy)  // the row the input ends inside, with no line end
  Value csv_t_, csv_x1_;

  friend class PrintoutStream;
};

PrintoutStream::PrintoutStream(std::istream& in, std::string name)
    : impl_(std::make_unique<Impl>(in, std::move(name))) {}
PrintoutStream::~PrintoutStream() = default;

PrintoutStream::Item PrintoutStream::next() {
  if (impl_->finished_after_table_ && !impl_->csv_) {
    impl_->finished_ = true;
    impl_->table_ready_ = false;
    return Item::end;
  }
  return impl_->next();
}
const Run& PrintoutStream::run() const { return impl_->run(); }
int PrintoutStream::run_number() const { return impl_->run_number(); }
const Table& PrintoutStream::table() const { return impl_->table(); }
Source PrintoutStream::source() const { return impl_->source(); }
const std::string& PrintoutStream::name() const { return impl_->name(); }
const Table& PrintoutStream::table_header() const { return impl_->table_; }
std::size_t PrintoutStream::values() const { return impl_->values(); }
std::string_view PrintoutStream::field(std::size_t i) const { return impl_->field(i); }
Value PrintoutStream::value(std::size_t i) const { return impl_->value(i); }
Value::Kind PrintoutStream::number(std::size_t i, double& x) const { return impl_->number(i, x); }
std::string_view PrintoutStream::fields() const { return impl_->fields(); }
bool PrintoutStream::plain() const { return !impl_->csv_ && impl_->plain_; }

}  // namespace solwave::printout
