// The two runtimes whose printouts solwave reproduces, and the two ways of
// reading blanks on a card.
#pragma once

namespace solwave::fio {

// Output dialect: whose formatted-output library the printout imitates.
enum class Dialect {
  gfortran,  // GNU Fortran 12 libgfortran: optional leading zero where it fits, -0.00000
  f2c,       // libf2c: never a leading zero before the point, no sign on a printed zero
};

// How blanks inside a numeric input field are read.
enum class BlankMode {
  null,  // BLANK='NULL' (gfortran's default): blanks are ignored
  zero,  // FORTRAN 66 / BZ: every blank of the card's 80 columns is a zero
};

}  // namespace solwave::fio
