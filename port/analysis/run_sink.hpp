// The one way `solwave plot` and `solwave analyze` receive their input,
// whether a deck run in-process or a printout read back: each run's
// parameters, then each printed timestep's string, one at a time, as the
// run goes. Nothing here holds more than one timestep; what a command keeps
// is its sink's choice (plot_request.hpp, timeline.hpp).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace solwave::analysis {

// Where the numbers came from: a deck gives the values the program read
// (single precision, exactly); a printout only what its FORMATs printed,
// DX to F5.3 and DT to F7.5 (unless --dx / --dt supplied them); the CSV
// table of `run --format csv` exact values but not every header item.
enum class Provenance { deck, printout, csv };

// A run's parameters, as the program read them or as its header printed
// them. A value the input does not carry is NaN.
struct RunHeader {
  int number = 1;                  // which run of the job, from 1
  int particles = 0;               // N: P_0 .. P_{N-1}
  int tension_formula = 1;         // ITEN
  double eps = 0;                  // EPS
  double timestep = 0;             // DT
  double segment = 0;              // DX
  double mass = 0;                 // MASS
  double reference_tension = 0;    // T0
  std::vector<double> velocities;  // the header's VELOCITIES= items, in order
  Provenance provenance = Provenance::deck;
  bool dx_exact = true;  // segment is the program's value (deck, CSV, --dx)
  bool dt_exact = true;  // timestep is the program's value (deck, CSV, --dt)
  int line = 0;          // the printout's line of the header (0: a deck)
};

// The first value of a timestep that is no number: where a run blew up.
struct BadValue {
  int particle = 0;  // P_i
  std::string what;  // "NaN", "Infinity", "-Infinity", "a field of asterisks"
};

// One printed timestep t_k.
struct Profile {
  int timestep = 0;              // k
  std::span<const double> y;     // y_{i,k} of P_0 .. P_{N-1}; NaN for a
                                 // field of asterisks
  std::optional<double> energy;  // E_k: the core's (a deck), or a CSV table's energy column
  bool complete = true;          // false: the printout ends inside this
                                 // table, y holds fewer than N values
  int line = 0;                  // the printout's line of TIMESTEP= (0: a deck)
  std::optional<BadValue> bad;   // the first value that is no number
};

class RunSink {
 public:
  virtual ~RunSink() = default;
  virtual void begin_run(const RunHeader& run) = 0;
  virtual void profile(const RunHeader& run, const Profile& profile) = 0;
  virtual void end_run(const RunHeader& /*run*/) {}
};

// The first non-finite value of y, if any (a deck's float NaN or infinity).
std::optional<BadValue> first_bad_value(std::span<const double> y);

}  // namespace solwave::analysis
