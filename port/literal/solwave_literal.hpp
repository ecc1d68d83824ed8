// The line-for-line translation of legacy/solwave.f: the reference engine.
#pragma once

#include "arith/arithmetic_model.hpp"
#include "core/observer.hpp"
#include "fortran_io/card_reader.hpp"
#include "fortran_io/printer.hpp"

namespace solwave::literal {

// Runs the 1972 program on the deck until its STOP. Bad cards and the
// program's own faults (IPRINT = 0, subscripts outside DIMENSION 510) throw
// fio::DeckError; everything printed before is already in the printer.
// With stop, asked after every step (statement 180), core::RunStopped once
// it is requested.
void run(fio::CardReader& cards, fio::Printer& printer, const core::StopRequest* stop = nullptr);

// The same program with REAL a 1972 machine's (docs/arithmetic.md): its
// operations, its SQRT, and its decimal input and F output conversions.
void run(fio::CardReader& cards, fio::Printer& printer, const arith::ArithmeticModel& machine,
         const core::StopRequest* stop = nullptr);

}  // namespace solwave::literal
