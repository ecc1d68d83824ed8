// Watches a printout as it is printed for a run that blows up: the first
// printed timestep of each run that holds a NaN, an infinity or a field of
// asterisks (a value F10.5 cannot hold) is told once, on standard error
// only, naming the run, the timestep and the particle. It reads the records
// the printer is given, so it works the same for either engine and dialect:
// "     N= ..." begins a run, " TIMESTEP= K" a table, and the 10F10.5
// records after it hold Y(1), Y(2), ... (particle P0 is Y(1)). A CSV table
// (run,timestep,t,particle,x,y,v) is read by its columns. A record the
// printer's formatter vouches holds numbers only (fio::RecordContent) is
// counted, not read: its text would say the same.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "fortran_io/printer.hpp"

namespace solwave::cli {

class BlowupWatch : public fio::RecordObserver {
 public:
  explicit BlowupWatch(std::string deck_name) : deck_name_(std::move(deck_name)) {}
  void record(std::string_view record, fio::RecordContent content) override;
  // A batch of a table's records is counted without being read when it is
  // vouched for or the run was warned of; any other goes to record() one
  // by one, as fio::RecordObserver::records does.
  void records(std::string_view text, std::size_t count, std::uint64_t not_numbers) override;
  int warnings() const { return warnings_; }

 private:
  void table_record(std::string_view record, fio::RecordContent content);
  void csv_record(std::string_view record);
  void warn(long run, std::string_view timestep, long index, std::string_view field);

  std::string deck_name_;
  bool csv_ = false;
  long run_ = 0;
  bool warned_ = false;  // run_ has been told of
  bool in_table_ = false;
  std::string timestep_;  // as printed: "215", or "*****"
  long values_ = 0;       // values of the table so far
  int warnings_ = 0;
  long csv_warned_run_ = 0;
};

}  // namespace solwave::cli
