// What `solwave plot` draws: a report's figure, or chosen timesteps and
// particles of chosen runs, built from the input as it streams by
// (PlotBuilder, a RunSink): only the panels drawn are kept, each curve at
// most two points a pixel column.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/figures.hpp"
#include "analysis/run_sink.hpp"
#include "analysis/series.hpp"
#include "analysis/svg_plot.hpp"

namespace solwave::analysis {

struct PlotRequest {
  std::optional<int> figure;                         // 1 .. 9: its timesteps, particles, runs
  std::vector<int> timesteps;                        // empty: every printed timestep
  std::optional<int> first_particle, last_particle;  // absent: all
  std::optional<int> run;                            // the (first) run drawn; absent: all runs,
                                                     // or for a figure the run whose parameters
                                                     // are the figure's
  bool overlay = false;                              // the runs drawn over each other in one
                                                     // panel per timestep, each its own dashes
  FigureStyle style = FigureStyle::boxed;
};

// What a plot may hold: its output is bounded by these and by the points of
// a curve (at most 2 * kPlotColumns + 2).
inline constexpr std::size_t kMaxPanels = 200;
inline constexpr std::size_t kMaxCurves = 400;
inline constexpr std::size_t kMaxOverlayRuns = 12;
static_assert(kMaxOverlayRuns <= kMarks, "each run of an overlay has its own mark");

// A request the input cannot serve (a timestep it did not print, a run it
// does not have, particles outside the string, more than a figure holds).
class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class PlotBuilder : public RunSink {
 public:
  // Throws PlotError for a request no input can serve (no such figure,
  // more timesteps than kMaxPanels). warn: what a run says as it goes (a
  // blow-up, a cut table).
  PlotBuilder(const PlotRequest& request, std::function<void(const std::string&)> warn);
  void begin_run(const RunHeader& run) override;
  void profile(const RunHeader& run, const Profile& profile) override;
  void end_run(const RunHeader& run) override;

  // The plot; warnings about the input against the figure asked for go to
  // warn. Throws PlotError.
  Plot finish();

 private:
  struct Kept {
    RunHeader run;
    std::vector<std::pair<int, Curve>> curves;  // by timestep, as printed
    std::vector<int> cut;                       // timesteps cut short
    bool blown = false;
    bool role[2] = {false, false};  // has the figure's parameters, as its run 1 / 2
  };
  bool keeps(const RunHeader& run, bool roles[2]) const;
  bool wanted(int timestep) const;
  Curve curve_of(const RunHeader& run, const Profile& profile) const;
  std::vector<const Kept*> choose();

  PlotRequest request_;
  const Figure* figure_ = nullptr;
  std::vector<int> listed_;  // the figure's or the request's, each once
  std::function<void(const std::string&)> warn_;
  std::vector<Kept> kept_;
  Kept* current_ = nullptr;
  int runs_seen_ = 0;
  std::size_t curves_ = 0;
  bool previous_role0_ = false;
  std::vector<int> matches_;  // runs (or first runs) with the figure's parameters
};

// The plot of a whole series, and in warnings what make_plot warns.
Plot make_plot(const Series& series, const PlotRequest& request,
               std::vector<std::string>& warnings);

// Whether the run has figure's parameters as its run role (0 or 1): N = 101,
// DX, EPS, DT and the header's velocities.
bool figure_matches(const Figure& figure, const RunHeader& run, int role);

// What differs between the figure and the runs asked to draw it (another
// EPS or DT than the report's), as warnings; runs[j] is the figure's j-th.
std::vector<std::string> figure_mismatches(const Figure& figure,
                                           const std::vector<const RunHeader*>& runs);

// "15,100,200" as timesteps; "25:75" as particles. Throw PlotError.
std::vector<int> parse_timesteps(const std::string& list);
std::pair<int, int> parse_particles(const std::string& range);

// A REAL as the notes print it: 0.02, 0.001, 0.
std::string short_number(double value);

// "EPS = 0.02", or "EPS unknown" for a value the input does not carry (a
// CSV table's EPS and MASS): never "nan".
std::string parameter_text(const std::string& name, double value);

}  // namespace solwave::analysis
