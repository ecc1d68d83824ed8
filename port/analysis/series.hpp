// What `solwave plot` and `solwave analyze` work on: each run of a job and
// the string at every timestep the job printed, as the printout shows it.
//
// The input is a card deck or a printout. A deck is run in-process through
// the modern core, in single precision as the 1972 program, with the
// core's energy line after each printed timestep; its printout is then read
// back like any other. So a deck and its printout give the same positions,
// to the five decimals of FORMAT 2003, and so the same figures and numbers;
// only a deck has the energy.
#pragma once

#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace solwave::analysis {

// The string at one printed timestep t_k.
struct Snapshot {
  int timestep = 0;                 // k
  std::vector<double> y;            // y_{i,k} of P_0 .. P_{N-1}, as printed;
                                    // NaN for a field of asterisks or NaN
  std::optional<double> energy;     // the core's total energy E_k (deck only)
};

// One run: the parameters its header prints, and its printed timesteps.
struct RunSeries {
  int number = 1;          // which run of the job, from 1
  int particles = 0;       // N
  double eps = 0;          // EPS
  double timestep = 0;     // DT
  double segment = 0;      // DX
  double mass = 0;         // MASS
  double reference_tension = 0;  // T0
  std::vector<Snapshot> snapshots;  // in printed order

  // The snapshot of timestep k, or nullptr if the run did not print it.
  const Snapshot* find(int k) const;
};

enum class InputKind { deck, printout };

struct Series {
  InputKind kind = InputKind::printout;
  std::vector<RunSeries> runs;
};

// A printout's first record is PRINT 2000's "1" alone, and each table has a
// " TIMESTEP=" record; a deck has neither.
InputKind detect_input(std::string_view text);

// Reads a deck (running it) or a printout. A bad deck throws fio::DeckError,
// a bad printout printout::PrintoutError. Warnings of the core (ITEN out of
// range, N above 510) go to warnings.
Series read_series(std::string_view text, const std::string& name, std::ostream& warnings);

// The whole of a file, or of standard input for "-"; a file that cannot be
// read throws InputError "cannot open: REASON".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
std::string read_input(const std::string& path);

}  // namespace solwave::analysis
