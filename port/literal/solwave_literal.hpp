// The line-for-line translation of legacy/solwave.f: the reference engine.
#pragma once

#include <vector>

#include "arith/arithmetic_model.hpp"
#include "arith/historical_float.hpp"
#include "core/observer.hpp"
#include "fortran_io/card_reader.hpp"
#include "fortran_io/printer.hpp"

namespace solwave::literal {

// What the command is shown of a run, beside the program: the observers
// (the blow-up watch) as the core's driver shows them a run, begin_run()
// after its cards are read and observe() at TIMESTEP 0 and after each PRINT
// 2003 (its Y, V(I,2) and A(I,2), K, and the run's cards as a RunSetup);
// stop, asked after every step (statement 180): core::RunStopped once it is
// requested.
template <class REAL>
struct RunHooks {
  std::vector<core::Observer<REAL>*> observers;
  const core::StopRequest* stop = nullptr;
};

// Runs the 1972 program on the deck until its STOP. Bad cards and the
// program's own faults (IPRINT = 0, subscripts outside DIMENSION 510) throw
// fio::DeckError; everything printed before is already in the printer.
void run(fio::CardReader& cards, fio::Printer& printer, const RunHooks<float>& hooks = {});

// The same program with REAL a 1972 machine's (docs/arithmetic.md): its
// operations, its SQRT, and its decimal input and F output conversions.
void run(fio::CardReader& cards, fio::Printer& printer, const arith::ArithmeticModel& machine,
         const RunHooks<arith::HistoricalFloat>& hooks = {});

}  // namespace solwave::literal
