#include "analysis/animation_builder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/plot_request.hpp"
#include "analysis/svg_plot.hpp"
#include "analysis/timeline.hpp"

namespace solwave::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

constexpr AnimationStroke kStrokes[kMaxAnimationRuns] = {AnimationStroke::solid,
                                                         AnimationStroke::dotted,
                                                         AnimationStroke::dashed,
                                                         AnimationStroke::dash_dot};

std::string runs_text(int count) { return fmt::format("{} run{}", count, count == 1 ? "" : "s"); }

// "second", "3rd", "4th", "21st".
std::string ordinal(long n) {
  if (n == 2) return "second";
  const char* suffix = n % 100 / 10 == 1 ? "th"
                       : n % 10 == 1     ? "st"
                       : n % 10 == 2     ? "nd"
                       : n % 10 == 3     ? "rd"
                                         : "th";
  return fmt::format("{}{}", n, suffix);
}

// x = i dx as the program computes X(I) = (I-1)*DX, in single precision
// when DX is a REAL (a deck, a printout), else in double (a double-
// precision CSV).
double particle_x(long i, double dx) {
  const float single = static_cast<float>(dx);
  if (static_cast<double>(single) == dx) return static_cast<float>(i) * single;
  return static_cast<double>(i) * dx;
}

}  // namespace

AnimationBuilder::AnimationBuilder(AnimationRequest request,
                                   std::function<void(const std::string&)> warn)
    : request_(std::move(request)), warn_(std::move(warn)) {
  first_run_ = request_.overlay ? 1 : request_.run.value_or(1);
  every_ = std::max(1, request_.every);
  // Each timestep once, in the order first listed: a frame twice would
  // play the same string twice.
  for (int k : request_.timesteps)
    if (std::find(listed_.begin(), listed_.end(), k) == listed_.end()) listed_.push_back(k);
}

std::size_t AnimationBuilder::values_per_frame() const {
  std::size_t values = 0;
  for (const Played& p : played_) values += p.x.size();
  return values;
}

void AnimationBuilder::begin_run(const RunHeader& run) {
  ++runs_seen_;
  current_ = nullptr;
  const int last_run = request_.overlay ? first_run_ + kMaxAnimationRuns - 1 : first_run_;
  if (run.number < first_run_ || run.number > last_run) return;  // counted only
  int a = 0, b = run.particles - 1;
  if (request_.particles) std::tie(a, b) = *request_.particles;
  if (a < 0 || b >= run.particles || a > b)
    throw PlotError(fmt::format("run {} has particles P0 to P{}, not P{} to P{}", run.number,
                                run.particles - 1, a, b));
  Played p;
  p.run = run;
  p.first = a;
  p.last = b;
  const long count = static_cast<long>(b) - a + 1;
  p.sampled = count > 2 * kPlotColumns;
  if (!p.sampled) {
    for (int i = a; i <= b; ++i) p.x.push_back(particle_x(i, run.segment));
  } else {
    // Two slots a pixel column: its first and its last particle's x.
    for (long c = 0; c < kPlotColumns; ++c) {
      const long lo = a + (c * count + kPlotColumns - 1) / kPlotColumns;
      const long hi = a + ((c + 1) * count + kPlotColumns - 1) / kPlotColumns - 1;
      p.x.push_back(particle_x(lo, run.segment));
      p.x.push_back(particle_x(hi, run.segment));
    }
  }
  const bool lead = played_.empty();
  played_.push_back(std::move(p));
  current_ = &played_.back();
  if (lead) {
    for (const Figure& figure : figures())
      if (figure_matches(figure, run, 0))
        figures_.emplace_back(&figure, std::vector<bool>(figure.timesteps.size(), false));
    if (!listed_.empty() && listed_.size() * values_per_frame() > kMaxAnimationValues)
      throw PlotError(fmt::format(
          "{} timesteps of {} positions are more than a page holds ({}): choose fewer timesteps, "
          "or fewer particles with --particles",
          listed_.size(), values_per_frame(), kMaxAnimationValues));
  } else {
    // A later run of an overlay: the lead's frames, NaN until it prints them.
    current_->frames.assign(frames_.size(), std::vector<double>(current_->x.size(), kNaN));
    current_->filled.assign(frames_.size(), 0);
    while (frames_.size() * values_per_frame() > kMaxAnimationValues && listed_.empty()) thin();
  }
}

std::vector<double> AnimationBuilder::slots(const Played& p, const Profile& profile) const {
  const std::size_t n = profile.y.size();
  auto y_at = [&](long i) {
    return static_cast<std::size_t>(i) < n ? profile.y[static_cast<std::size_t>(i)] : kNaN;
  };
  std::vector<double> out;
  out.reserve(p.x.size());
  if (!p.sampled) {
    for (int i = p.first; i <= p.last; ++i) out.push_back(y_at(i));
    return out;
  }
  // The lowest and the highest point of each column, in the string's order;
  // a column holding a value that is no number breaks the line after it.
  const long count = static_cast<long>(p.last) - p.first + 1;
  for (long c = 0; c < kPlotColumns; ++c) {
    const long lo = p.first + (c * count + kPlotColumns - 1) / kPlotColumns;
    const long hi = p.first + ((c + 1) * count + kPlotColumns - 1) / kPlotColumns - 1;
    long low = -1, high = -1;
    bool broken = false;
    for (long i = lo; i <= hi; ++i) {
      const double y = y_at(i);
      if (!std::isfinite(y)) {
        broken = true;
        continue;
      }
      if (low < 0 || y < y_at(low)) low = i;
      if (high < 0 || y > y_at(high)) high = i;
    }
    if (low < 0) {
      out.push_back(kNaN);
      out.push_back(kNaN);
      continue;
    }
    out.push_back(y_at(std::min(low, high)));
    out.push_back(broken ? kNaN : y_at(std::max(low, high)));
  }
  return out;
}

void AnimationBuilder::thin() {
  // Every second kept frame goes: those whose place among the lead's whole
  // tables is not a multiple of the doubled stride.
  every_ *= 2;
  std::vector<std::size_t> keep;
  for (std::size_t f = 0; f < frames_.size(); ++f)
    if (frames_[f].printed % every_ == 0) keep.push_back(f);
  auto select = [&](auto& list) {
    std::size_t to = 0;
    for (std::size_t f : keep) {
      if (to != f) list[to] = std::move(list[f]);  // never a vector moved into itself
      ++to;
    }
    list.resize(to);
  };
  select(frames_);
  for (Played& p : played_) {
    select(p.frames);
    select(p.filled);
  }
}

void AnimationBuilder::profile(const RunHeader& run, const Profile& profile) {
  if (!current_) return;
  Played& p = *current_;
  const bool lead = current_ == &played_.front();
  if (!profile.complete) {
    if (lead) cut_.push_back(profile.timestep);
    if (warn_) warn_(cut_message(run, profile.timestep, profile.line, profile.y.size()));
    return;
  }
  if (profile.bad && !p.blown) {
    p.blown = true;
    if (warn_)
      warn_(fmt::format(
          "run {} blows up at timestep {}: P{} is {}; its values that are no number are not drawn",
          run.number, profile.timestep, profile.bad->particle, profile.bad->what));
  }
  if (!lead) {
    // The lead's frame of this timestep, the first of them not yet filled.
    for (std::size_t f = 0; f < frames_.size(); ++f)
      if (frames_[f].timestep == profile.timestep && !p.filled[f]) {
        p.frames[f] = slots(p, profile);
        p.filled[f] = 1;
        break;
      }
    return;
  }
  for (auto& [figure, seen] : figures_)
    for (std::size_t j = 0; j < figure->timesteps.size(); ++j)
      if (figure->timesteps[j] == profile.timestep) seen[j] = true;
  const long place = printed_++;
  if (!listed_.empty()) {
    if (std::find(listed_.begin(), listed_.end(), profile.timestep) == listed_.end()) return;
    for (const Kept& k : frames_)
      if (k.timestep == profile.timestep) return;  // printed twice: the first is played
  } else if (place % every_ != 0) {
    return;
  }
  frames_.push_back({profile.timestep, profile.timestep * run.timestep, place});
  p.frames.push_back(slots(p, profile));
  p.filled.push_back(1);
  while (listed_.empty() && frames_.size() * values_per_frame() > kMaxAnimationValues) thin();
}

void AnimationBuilder::end_run(const RunHeader&) { current_ = nullptr; }

Animation AnimationBuilder::finish() {
  if (runs_seen_ == 0) throw PlotError("the input has no run");
  if (first_run_ > runs_seen_)
    throw PlotError(fmt::format("the input has {}, not run {}", runs_text(runs_seen_), first_run_));
  if (request_.overlay && runs_seen_ > kMaxAnimationRuns)
    throw PlotError(fmt::format(
        "the input has {} runs; an overlay tells at most {} apart (choose one with --run)",
        runs_seen_, kMaxAnimationRuns));
  const Played& lead = played_.front();

  Animation animation;
  animation.title = request_.title;
  animation.fps = request_.fps;
  if (!listed_.empty()) {
    // In the order listed.
    std::vector<std::size_t> order;
    for (int k : listed_) {
      std::size_t f = 0;
      while (f < frames_.size() && frames_[f].timestep != k) ++f;
      if (f == frames_.size())
        throw PlotError(std::find(cut_.begin(), cut_.end(), k) != cut_.end()
                            ? fmt::format("run {}'s timestep {} is cut: the printout ends "
                                          "inside its table",
                                          lead.run.number, k)
                            : fmt::format("run {} did not print timestep {}", lead.run.number, k));
      order.push_back(f);
    }
    for (std::size_t f : order) animation.frames.push_back({frames_[f].timestep, frames_[f].t});
    for (Played& p : played_) {  // moved, not copied: finish() is the end
      AnimationRun out;
      for (std::size_t f : order) out.frames.push_back(std::move(p.frames[f]));
      animation.runs.push_back(std::move(out));
    }
  } else {
    for (const Kept& k : frames_) animation.frames.push_back({k.timestep, k.t});
    for (Played& p : played_) {
      AnimationRun out;
      out.frames = std::move(p.frames);
      animation.runs.push_back(std::move(out));
    }
  }
  for (std::size_t r = 0; r < played_.size(); ++r) {
    const Played& p = played_[r];
    AnimationRun& out = animation.runs[r];
    out.stroke = kStrokes[r];
    out.x = p.x;
    out.label = fmt::format("run {}: {}", p.run.number, parameter_text("EPS", p.run.eps));
    animation.notes.push_back(
        fmt::format("run {}: N = {}, {}, {}, {}, {}{}", p.run.number, p.run.particles,
                    parameter_text("DX", p.run.segment), parameter_text("DT", p.run.timestep),
                    parameter_text("EPS", p.run.eps), parameter_text("MASS", p.run.mass),
                    p.run.provenance == Provenance::csv ? " (a CSV table carries N, DX and DT only)"
                                                        : ""));
    if (p.sampled)
      animation.notes.push_back(fmt::format(
          "run {}: {} particles, more than the {} pixel columns: each column's lowest and "
          "highest point is played",
          p.run.number, p.last - p.first + 1, kPlotColumns));
  }
  if (played_.size() > 1)
    animation.notes.push_back(fmt::format("t is timestep times run {}'s DT", lead.run.number));
  if (every_ > request_.every)
    animation.notes.push_back(fmt::format(
        "every {} printed timestep is played, {} of {}: every {} would be more than the {} "
        "positions a page holds",
        ordinal(every_), frames_.size(), printed_,
        request_.every > 1 ? ordinal(request_.every) : std::string("one"), kMaxAnimationValues));
  else if (every_ > 1)
    animation.notes.push_back(fmt::format("every {} printed timestep is played, {} of {}",
                                          ordinal(every_), frames_.size(), printed_));
  std::vector<const Figure*> matched;
  for (const auto& [figure, seen] : figures_)
    if (std::all_of(seen.begin(), seen.end(), [](bool s) { return s; })) matched.push_back(figure);
  if (!matched.empty()) {
    animation.marked_timesteps = matched.front()->timesteps;
    animation.marks_label = fmt::format("Figure {}", matched.front()->number);
    animation.notes.push_back("marked under the slider: the timesteps " + animation.marks_label +
                              " of the report shows (the run has its parameters)");
  }
  return animation;
}

}  // namespace solwave::analysis
