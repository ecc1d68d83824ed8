// The waves of a run followed from one printed timestep to the next: their
// speeds, and when two merge into one and separate again.
//
// From one printed timestep to the next, with the waves of each numbered
// 1, 2, ... from the left:
//   - as many waves as before: each is the one at the same place in order
//     (waves pass through each other only by merging first);
//   - fewer: a wave that is the nearest wave of two or more earlier ones and
//     lies between them is their merger; otherwise an earlier wave that is
//     no later wave's nearest is lost (a crest sank below the threshold);
//   - more: two or more waves whose nearest earlier wave is one merged wave,
//     and that lie on both sides of it, are its separation; otherwise the
//     nearest of them continues it and the others are new (found).
// Elsewhere a wave and the earlier one nearest to it, each the other's
// nearest, are the same wave. A merged wave stays merged until it
// separates.
//
// The speed of a wave that continues is the distance its crest moved over
// the time between the two printed timesteps, in x units per unit time. A
// crest can jump inside a wide wave (the higher of two humps changes); a
// move of more than three times the linear string's wave speed
// c0 = sqrt(T0 dx/m) plus two particles gives no speed.
#pragma once

#include <optional>
#include <vector>

#include "analysis/series.hpp"
#include "analysis/wave_finder.hpp"

namespace solwave::analysis {

enum class Origin { found, continues, merge, separation };

struct TrackedWave {
  Wave wave;
  int number = 0;                // 1, 2, ... from the left at its timestep
  Origin origin = Origin::found;
  std::vector<int> from;         // numbers at the previous printed timestep
  std::optional<double> speed;   // since the previous printed timestep
  bool merged = false;           // a merger, not yet separated
};

struct Step {
  int timestep = 0;
  double time = 0;                // t_k = k dt
  std::optional<double> energy;   // from the core, deck input only
  std::vector<TrackedWave> waves;
  std::vector<int> lost;          // numbers at the previous step that ended
};

struct RunAnalysis {
  const RunSeries* run = nullptr;
  double largest = 0;             // the y of largest magnitude of the run
  int largest_timestep = 0;       // where it was printed
  WaveCriteria criteria;
  std::vector<Step> steps;
};

// Analyses the run's printed timesteps, or only those listed in
// timesteps when it is not empty (the criteria are the whole run's).
RunAnalysis analyse_run(const RunSeries& run, const std::vector<int>& timesteps = {});

// The linear string's wave speed sqrt(T0 dx / m), x units per unit time.
double linear_wave_speed(const RunSeries& run);

}  // namespace solwave::analysis
