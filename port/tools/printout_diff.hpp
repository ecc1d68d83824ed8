// `solwave diff`: two printouts compared as tables, not as text, read as
// two PrintoutStreams in lockstep, so that at most one table of each is
// held whatever their size. Runs are matched by order (or as --run
// chooses), their headers compared; TIMESTEP tables by timestep (tables
// headed "*****" by their order among such tables); values by particle.
// Both dialects are read, so the gfortran and the f2c printouts of one deck
// are the same printout; a printout rendered for a line printer and the CSV
// table of `run --format csv` are read as the printout they stand for.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>

#include "fortran_io/placed_error.hpp"
#include "printout/printout_reader.hpp"
#include "printout/printout_stream.hpp"

namespace solwave::tools {

struct DiffOptions {
  double tolerance = 0;         // absolute; numbers within it are the same
  int run_a = 0;                // compare run run_a of A with run run_b of B;
  int run_b = 0;                // 0: every run, in order
  bool all = false;             // list every differing value in the report
  std::ostream* csv = nullptr;  // every differing value as a CSV row
};

// The header line of DiffOptions::csv.
inline constexpr const char* kDiffCsvHeader = "run_a,run_b,table,timestep,particle,a,b,difference";

// A run that --run names and one of the printouts does not have; where()
// is that printout's name.
class DiffError : public fio::PlacedError {
 public:
  using PlacedError::PlacedError;
};

// A finite double of 0 or more as the decimal it was read from: its
// shortest round trip (every value the program or `run --format csv`
// prints has so few digits that it is that).
struct Decimal {
  Decimal() = default;
  explicit Decimal(double x);
  bool negative = false;
  std::string digits;  // no leading zeros; empty for 0
  int exponent = 0;    // the value is digits x 10^exponent
  // At least `decimals` decimals: "0.00001", "0.50000" for 5.
  std::string text(int decimals = 0) const;
};

// --tol: two numbers are the same when their decimals differ by at most
// it, exactly (0.23310 and 0.23311 are within 0.00001).
class Tolerance {
 public:
  explicit Tolerance(double value);
  bool holds(double a, double b) const;  // |a - b| <= tolerance, as decimals
  std::string text() const;              // "0.00001"
  double value() const { return value_; }

 private:
  Decimal decimal_;
  double value_ = 0;
  std::int64_t units_ = 0;  // floor(tolerance x 10^5), for two F10.5 values
};

// |a - b| of two printed values, exactly, as a decimal with at least
// `decimals` decimals.
std::string difference_text(double a, double b, int decimals = 0);

// Two printed values are the same when both are numbers within the
// tolerance (-0 is 0: gfortran "-0.00000" is libf2c ".00000"), both
// overflowed (all asterisks), both NaN of any sign or spelling, or both an
// infinity of one sign.
bool same_value(const printout::Value& a, const printout::Value& b, const Tolerance& tolerance);
bool same_value(const printout::Value& a, const printout::Value& b, double tolerance);

// Writes the report (see docs/commands/diff.md) and returns whether the
// printouts are the same. Throws PrintoutError for a damaged printout, and
// DiffError for a run --run names that is not there.
bool diff_printouts(printout::PrintoutStream& a, printout::PrintoutStream& b,
                    const DiffOptions& options, std::ostream& report);

}  // namespace solwave::tools
