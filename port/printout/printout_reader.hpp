// Reading a printout back: the page ejects, run headers (FORMATs 2001 and
// 2004) and TIMESTEP tables (2002, 2003) of either dialect, as data. Used by
// `solwave diff` to compare printouts as tables and by `solwave plot` and
// `solwave analyze` to draw and measure a printout that came from elsewhere.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace solwave::printout {

// One printed field of 2003 (F10.5), 2004 (F5.0) or the header.
struct Value {
  // overflow: all asterisks. absent: the source does not carry it (a
  // header item of a CSV table), or a printout rendered for a line printer
  // lost the first column of the field, which then held a sign or a digit
  // (text holds what is left, after a '?').
  enum Kind { number, overflow, nan, infinity, absent } kind = number;
  double value = 0;  // the number; NaN for overflow, nan and absent; +-inf for infinity
  std::string text;  // the field as printed, blanks included (CSV: the CSV field)
};

struct Table {
  int timestep = 0;              // K of " TIMESTEP=     K"; -1 when printed "*****"
  bool timestep_printed = true;  // false: K above 99999 printed "*****" by I5; such
                                 // tables can be told apart only by their order
  int line = 0;                  // 1-based line of the TIMESTEP record
  std::vector<Value> y;          // Y(1..N), ten a line
  bool complete = true;          // false: the input ended inside this table (a cut
                                 // printout), so y holds fewer than N values
  std::optional<double> energy;  // E_k: the energy column of `run --format csv
                                 // --energy` (its first row's)
};

struct Run {
  int line = 0;           // 1-based line of the run's "N=" record
  bool new_page = false;  // a "1" (PRINT 2000) came before it
  Value n, tension_formula, mass, t0, alpha, g, eps, dt, dx;  // FORMAT 2001's items
  // The items of both PRINT 2004 statements, in order. Where the first list
  // ends cannot always be told from the printout (a list of 6 items fills its
  // record exactly), so they are kept as one list.
  std::vector<Value> velocities;
  std::vector<Table> tables;
  // A CSV source (`run --format csv`): its values are exact; it has no page
  // ejects and no VELOCITIES records, and of FORMAT 2001's items only N
  // (the particle count), DX and DT (see docs/printouts.md); the others
  // are Value::absent.
  bool exact = false;
};

struct Printout {
  std::vector<Run> runs;
};

// A line that is not part of a printout: "NAME:LINE: error: ...", NAME as
// messages name the input (the caller quotes it: quoting/printable.hpp).
class PrintoutError : public std::runtime_error {
 public:
  PrintoutError(const std::string& name, int line, const std::string& message);
  int line() const { return line_; }

 private:
  int line_;
};

// Parses a whole printout, of any source PrintoutStream reads
// (printout_stream.hpp), every table kept: for tests and small inputs.
// Throws PrintoutError as PrintoutStream::next does.
Printout read_printout(std::string_view text, const std::string& name);


}  // namespace solwave::printout
