// Watches a run's state for a blow-up: the first observed timestep of each
// run at which a position does not print as a number in the table (F10.5
// of FORMAT 2003 prints NaN, Infinity or asterisks for it), or, in a CSV
// table, at which x, y or v is not finite, is told once, on the warnings
// stream, naming the run, the timestep and the particle:
//
//   DECK: warning: run R blows up: timestep K prints "FIELD" for particle
//   Pi (Y(i+1)); the printout goes on as the program's
//
// (one line; the command puts its name before it). FIELD is the field as
// the table prints it, without its blanks. Both engines show their state
// to it (the core's driver, and the literal engine at each PRINT 2003), so
// it says the same for either engine, dialect and REAL; the printout is
// never read.
#pragma once

#include <ostream>
#include <string>
#include <utility>

#include "core/observer.hpp"
#include "fortran_io/dialect.hpp"

namespace solwave::core {

template <class Real>
class BlowupWatch : public Observer<Real> {
 public:
  // csv: the run prints the CSV table (deck/csv_table.hpp), not the printout.
  BlowupWatch(std::string deck_name, fio::Dialect dialect, bool csv, std::ostream& warnings)
      : deck_name_(std::move(deck_name)), dialect_(dialect), csv_(csv), warnings_(warnings) {}
  void observe(const RunSetup<Real>& run, const StringState<Real>& state) override;

 private:
  void warn(int run, long step, std::size_t particle, const std::string& field);

  std::string deck_name_;
  fio::Dialect dialect_;
  bool csv_;
  std::ostream& warnings_;
  int warned_run_ = 0;  // the run last warned of
};

}  // namespace solwave::core
