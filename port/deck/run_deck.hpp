// The deck front end of the modern core: reads a deck's cards with exactly
// the 1972 program's semantics and runs each run it describes, reporting to
// the observers the command asked for.
#pragma once

#include <ostream>

#include "core/observer.hpp"
#include "arith/arithmetic_model.hpp"
#include "fortran_io/card_reader.hpp"
#include "fortran_io/printer.hpp"

namespace solwave::core {

// historical: the REAL of an earlier machine, DeckOptions::arithmetic.
enum class Precision { single, double_precision, historical };
enum class TableFormat { printout, csv, none };  // none: no table, only observer

struct DeckOptions {
  Precision precision = Precision::single;
  arith::ArithmeticModel arithmetic;  // with Precision::historical
  TableFormat format = TableFormat::printout;
  bool energy = false;    // an energy line per printed timestep
  bool progress = false;  // progress on the warnings stream for long runs
  int threads = 1;        // threads for long strings; the same numbers on any count
  // One more observer of every single-precision run, after the table's:
  // plot and analyze take the exact values from it as the run goes.
  Observer<float>* observer = nullptr;
  // Asked after every step of every run (core/observer.hpp): the command's
  // termination signal. run_deck then throws core::RunStopped.
  const StopRequest* stop = nullptr;
  // A warning on warnings for each run that blows up (deck/blowup_watch.hpp).
  bool blowup_warnings = false;
};

// Runs every run of the deck, in order, until the program's STOP. Bad cards
// throw fio::DeckError after everything before them has been printed; so do
// IPRINT = 0 (after the run's TIMESTEP 0, where the program dies in MOD)
// and JV2 < 1 (V(0,2) does not exist). Warnings (ITEN out of range, N or JV
// beyond DIMENSION 510), and progress when options.progress, go to warnings
// as lines "DECK:CARD:COLUMN: warning: MESSAGE"; the command puts its name
// before each (port/command_io/diagnostics.hpp).
void run_deck(fio::CardReader& cards, fio::Printer& printer, const DeckOptions& options,
              std::ostream& warnings);

}  // namespace solwave::core
