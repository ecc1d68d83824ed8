// What `solwave animate` plays, built from the input as it streams by
// (AnimationBuilder, a RunSink): only the frames the page will hold are
// kept, so that its memory and the page's size are bounded whatever the
// run prints.
//
// The bound: at most kMaxAnimationValues positions in the page, over every
// frame of every run played. A string of more particles than the canvas
// has pixel columns keeps the lowest and the highest point of each column,
// as `plot` draws it. Without --timesteps, every printed timestep is played
// while the page holds them; past the bound, every second one, then every
// fourth, and so on (and the page says which). With --timesteps, the
// timesteps listed, each once, or an error if they are more than the page
// holds.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analysis/animation.hpp"
#include "analysis/figures.hpp"
#include "analysis/run_sink.hpp"

namespace solwave::analysis {

// 2^23 positions: a page of about 22 MB (a 16-bit value is 2.7 bytes of
// base64), which Chromium opens in a few seconds and plays at 60 frames a
// second (the 5.1 million of docs/commands/animate.md's long run), and
// about 70 MB of memory while the input is read.
inline constexpr std::size_t kMaxAnimationValues = std::size_t{1} << 23;

// The most runs an overlay tells apart: solid, dotted, dashed, dash-dot.
inline constexpr int kMaxAnimationRuns = 4;

struct AnimationRequest {
  std::optional<int> run;                        // the run played (default 1)
  bool overlay = false;                          // every run from the first, over each other
  std::vector<int> timesteps;                    // empty: every printed timestep
  std::optional<std::pair<int, int>> particles;  // P_A to P_B; absent: all
  int every = 1;                                 // every K-th printed timestep at least
  int fps = 10;
  std::string title;  // the input's file name
};

class AnimationBuilder : public RunSink {
 public:
  // warn: what a run says as it goes (a blow-up, a cut table).
  AnimationBuilder(AnimationRequest request, std::function<void(const std::string&)> warn);
  void begin_run(const RunHeader& run) override;
  void profile(const RunHeader& run, const Profile& profile) override;
  void end_run(const RunHeader& run) override;

  // The animation. Throws PlotError (plot_request.hpp) for what the input
  // cannot serve: a run or a timestep it does not have, too many runs to
  // overlay.
  Animation finish();

 private:
  struct Played {
    RunHeader run;
    int first = 0, last = 0;                  // the particles played
    bool sampled = false;                     // two points a pixel column
    std::vector<double> x;                    // x of each slot
    std::vector<std::vector<double>> frames;  // one per kept frame, slots
    std::vector<char> filled;                 // whether the run printed it
    bool blown = false;
  };
  struct Kept {
    int timestep = 0;
    double t = 0;
    long printed = 0;  // its place among the lead run's whole tables
  };
  std::vector<double> slots(const Played& played, const Profile& profile) const;
  std::size_t values_per_frame() const;
  void thin();

  AnimationRequest request_;
  std::function<void(const std::string&)> warn_;
  std::vector<int> listed_;  // the timesteps asked for, each once
  int first_run_ = 1;
  int runs_seen_ = 0;
  Played* current_ = nullptr;
  std::vector<Played> played_;
  std::vector<Kept> frames_;  // the lead run's kept timesteps
  std::vector<int> cut_;      // the lead's timesteps cut short
  long printed_ = 0;          // the lead's whole tables so far
  long every_ = 1;
  // The report's figures whose parameters the lead run has
  // (figure_matches), with which of their timesteps it printed.
  std::vector<std::pair<const Figure*, std::vector<bool>>> figures_;
};

}  // namespace solwave::analysis
