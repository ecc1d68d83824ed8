#include "cli/blowup_watch.hpp"

#include <charconv>
#include <cstdint>
#include <cstring>

#include "command_io/diagnostics.hpp"
#include "fortran_io/deck_error.hpp"

namespace solwave::cli {

using command_io::diagnose;
namespace {

// A value F10.5 printed as a number holds only digits, a sign, a point and
// blanks; NaN/nan, Infinity/inf and a field of asterisks hold none of them.
bool not_a_number(std::string_view field) {
  for (char c : field)
    if (c == '*' || c == 'N' || c == 'n' || c == 'I' || c == 'i') return true;
  return false;
}

// Whether text may hold such a field: a byte above '9' (every letter, and
// any byte that is not ASCII) or a '*', tested eight bytes at a time, so
// that a record of numbers is passed in a few operations. Only a record it
// finds is looked at field by field.
bool may_hold_not_a_number(std::string_view text) {
  constexpr std::uint64_t ones = 0x0101010101010101u, highs = 0x8080808080808080u;
  std::uint64_t found = 0;
  std::size_t at = 0;
  for (; at + 8 <= text.size(); at += 8) {
    std::uint64_t word;
    std::memcpy(&word, text.data() + at, 8);
    // Bytes below 0x80 plus 0x46 carry into their high bit from 0x3a
    // (one past '9') up, and never into the next byte.
    const std::uint64_t above_nine = (word & ~highs) + 0x46 * ones;
    // A zero byte where the word held a '*' (borrows make false hits only
    // above a true one).
    const std::uint64_t star = word ^ (0x2a * ones);
    found |= (word | above_nine | ((star - ones) & ~star)) & highs;
  }
  for (; at < text.size(); ++at) {
    const unsigned char c = static_cast<unsigned char>(text[at]);
    found |= c > '9' || c == '*';
  }
  return found != 0;
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  return text;
}

constexpr std::string_view kRun = "     N=";
constexpr std::string_view kTimestep = " TIMESTEP=";
constexpr std::string_view kCsvHeader = "run,timestep,t,particle,x,y,v";
constexpr std::size_t kField = 10;  // F10.5

}  // namespace

void BlowupWatch::record(std::string_view record, fio::RecordContent content) {
  if (record == kCsvHeader) {
    csv_ = true;
    return;
  }
  if (csv_) {
    csv_record(record);
    return;
  }
  if (record.substr(0, kRun.size()) == kRun) {
    ++run_;
    warned_ = false;
    in_table_ = false;
  } else if (record.substr(0, kTimestep.size()) == kTimestep) {
    in_table_ = true;
    timestep_ = std::string(trim(record.substr(kTimestep.size())));
    values_ = 0;
  } else if (in_table_) {
    table_record(record, content);
  }
}

void BlowupWatch::records(std::string_view text, std::size_t count, std::uint64_t not_numbers) {
  // Records of a table that hold numbers, or any once the run has been
  // warned of: counted without reading them. The printer's table makes only
  // records of whole fields of F10.5, but for an empty table's one empty
  // record (a batch of one, text "\n"), which ends the table as in
  // table_record.
  if (in_table_ && !csv_ && (not_numbers == 0 || warned_) && text.size() > count) {
    values_ += static_cast<long>((text.size() - count) / kField);
    return;
  }
  fio::RecordObserver::records(text, count, not_numbers);
}

void BlowupWatch::table_record(std::string_view record, fio::RecordContent content) {
  // A record of the table is whole fields of F10.5; anything else (an
  // energy line, the page eject "1") ends it.
  if (record.empty() || record.size() % kField != 0 || record.front() == '#') {
    in_table_ = false;
    return;
  }
  if (warned_ || content == fio::RecordContent::numbers || !may_hold_not_a_number(record)) {
    values_ += static_cast<long>(record.size() / kField);
    return;
  }
  for (std::size_t at = 0; at < record.size(); at += kField, ++values_) {
    const std::string_view field = record.substr(at, kField);
    if (!warned_ && not_a_number(field)) {
      warned_ = true;
      warn(run_, timestep_, values_, field);
    }
  }
}

void BlowupWatch::csv_record(std::string_view record) {
  // run,timestep,t,particle,x,y,v: the run and timestep as numbers, the
  // particle as P numbers it, y as printed.
  std::string_view fields[7];
  std::size_t count = 0;
  while (count < 7) {
    const std::size_t comma = record.find(',');
    fields[count++] = record.substr(0, comma);
    if (comma == std::string_view::npos) break;
    record.remove_prefix(comma + 1);
  }
  if (count != 7) return;
  long run = 0, particle = 0;
  std::from_chars(fields[0].data(), fields[0].data() + fields[0].size(), run);
  std::from_chars(fields[3].data(), fields[3].data() + fields[3].size(), particle);
  if (run == csv_warned_run_) return;
  for (int column : {4, 5, 6}) {
    if (not_a_number(fields[column])) {
      csv_warned_run_ = run;
      warn(run, fields[1], particle, fields[column]);
      return;
    }
  }
}

void BlowupWatch::warn(long run, std::string_view timestep, long index, std::string_view field) {
  ++warnings_;
  diagnose(
      "{}: warning: run {} blows up: timestep {} prints \"{}\" for particle P{} (Y({})); "
      "the printout goes on as the program's",
      deck_name_, run, fio::printable(timestep), fio::printable(trim(field)), index, index + 1);
}

}  // namespace solwave::cli
