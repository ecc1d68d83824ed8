// What `solwave plot` draws from a series: a report's figure, or chosen
// timesteps and particles of chosen runs.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/figures.hpp"
#include "analysis/series.hpp"
#include "analysis/svg_plot.hpp"

namespace solwave::analysis {

struct PlotRequest {
  std::optional<int> figure;     // 1 .. 9: its timesteps, particles, runs
  std::vector<int> timesteps;    // empty: every printed timestep
  std::optional<int> first_particle, last_particle;  // absent: all
  std::optional<int> run;        // the (first) run drawn; absent: all runs,
                                 // or run 1 for a figure
  bool overlay = false;          // the runs drawn over each other in one
                                 // panel per timestep: solid, dotted, dashed
};

// A request the series cannot serve (a timestep it did not print, a run it
// does not have, particles outside the string).
class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The plot, and in warnings anything about the input that differs from the
// figure it is asked to draw (another EPS or DT than the report's).
Plot make_plot(const Series& series, const PlotRequest& request,
               std::vector<std::string>& warnings);

// What differs between the figure and the runs asked to draw it (another
// EPS or DT than the report's), as warnings; runs[j] is the figure's j-th.
std::vector<std::string> figure_mismatches(const Figure& figure,
                                           const std::vector<const RunSeries*>& runs);

// "15,100,200" as timesteps; "25:75" as particles. Throw PlotError.
std::vector<int> parse_timesteps(const std::string& list);
std::pair<int, int> parse_particles(const std::string& range);

// A REAL as the notes print it: 0.02, 0.001, 0.
std::string short_number(double value);

}  // namespace solwave::analysis
