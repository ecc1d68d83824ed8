#include "analysis/timeline.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

#include <fmt/format.h>

#include "analysis/input_feed.hpp"

namespace solwave::analysis {

double linear_wave_speed(const RunHeader& run) {
  if (!(run.mass > 0) || !(run.reference_tension > 0) || !(run.segment > 0)) return 0;
  return std::sqrt(run.reference_tension * run.segment / run.mass);
}

namespace {

// The waves of one timestep by x, for finding the nearest to any x in
// log time: the nearest is the one of least |x_j - x| of smallest index j,
// as a walk over them all would find it (those of equal distance stand next
// to each other in x on either side, since the rounded distance grows with
// the true one).
class ByPlace {
 public:
  explicit ByPlace(const std::vector<TrackedWave>& waves) {
    // A NaN x (a printout whose DX is no number) is no wave's nearest, and
    // makes the first wave everyone's when it is the first's, as in the
    // walk, whose first distance would then be NaN.
    first_is_nan_ = !waves.empty() && std::isnan(waves.front().wave.x);
    for (std::size_t j = 0; j < waves.size(); ++j)
      if (!std::isnan(waves[j].wave.x)) order_.push_back({waves[j].wave.x, j});
    std::sort(order_.begin(), order_.end());
    // Where each run of equal x begins: its smallest index.
    run_start_.resize(order_.size());
    for (std::size_t k = 0; k < order_.size(); ++k)
      run_start_[k] = k > 0 && order_[k].first == order_[k - 1].first ? run_start_[k - 1] : k;
  }

  std::size_t nearest(double x) const {
    if (first_is_nan_ || !std::isfinite(x)) return 0;  // every distance NaN or infinite
    const auto at = std::lower_bound(order_.begin(), order_.end(), std::pair{x, std::size_t{0}});
    const std::size_t pos = static_cast<std::size_t>(at - order_.begin());
    double best_distance = std::numeric_limits<double>::infinity();
    std::size_t best = 0;
    auto offer = [&](std::size_t k) {
      const double d = std::abs(order_[k].first - x);
      const std::size_t j = order_[run_start_[k]].second;
      if (d < best_distance || (d == best_distance && j < best)) {
        best_distance = d;
        best = j;
      }
      return d;
    };
    // Rightward from pos, and leftward from pos - 1, one run of equal x at a
    // time, while the distance stays the least found.
    for (std::size_t k = pos; k < order_.size();) {
      if (offer(k) > best_distance) break;
      std::size_t next = k + 1;
      while (next < order_.size() && order_[next].first == order_[k].first) ++next;
      k = next;
    }
    for (std::size_t k = pos; k > 0;) {
      const std::size_t start = run_start_[k - 1];
      if (offer(start) > best_distance) break;
      k = start;
    }
    return best;
  }

 private:
  std::vector<std::pair<double, std::size_t>> order_;
  std::vector<std::size_t> run_start_;
  bool first_is_nan_ = false;
};

bool between(double x, const std::vector<TrackedWave>& waves, const std::vector<std::size_t>& of) {
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (std::size_t i : of) {
    low = std::min(low, waves[i].wave.x);
    high = std::max(high, waves[i].wave.x);
  }
  return low <= x && x <= high;
}

class Tracker {
 public:
  Tracker(const RunHeader& run) : run_(run), top_speed_(3 * linear_wave_speed(run)) {}

  // Links the waves of `now` to those of `before`, dt_k apart in time: the
  // crests to the crests, the troughs to the troughs.
  void link(const Step& before, Step& now) {
    for (int sign : {+1, -1}) {
      std::vector<TrackedWave> old, cur;
      std::vector<std::size_t> at;
      for (const TrackedWave& w : before.waves)
        if (w.wave.sign == sign) old.push_back(w);
      for (std::size_t j = 0; j < now.waves.size(); ++j)
        if (now.waves[j].wave.sign == sign) {
          cur.push_back(now.waves[j]);
          at.push_back(j);
        }
      link_signed(old, cur, now.time - before.time, now.lost);
      for (std::size_t j = 0; j < cur.size(); ++j) now.waves[at[j]] = cur[j];
    }
    std::sort(now.lost.begin(), now.lost.end());
  }

 private:
  void link_signed(const std::vector<TrackedWave>& old, std::vector<TrackedWave>& cur,
                   double elapsed, std::vector<int>& lost) {
    if (old.size() == cur.size()) {
      for (std::size_t i = 0; i < cur.size(); ++i) continues(old[i], cur[i], elapsed);
      return;
    }
    std::vector<bool> old_taken(old.size(), false), cur_taken(cur.size(), false);
    std::vector<std::size_t> down(old.size()), up(cur.size());
    if (!cur.empty()) {
      const ByPlace places(cur);
      for (std::size_t i = 0; i < old.size(); ++i) down[i] = places.nearest(old[i].wave.x);
    }
    if (!old.empty()) {
      const ByPlace places(old);
      for (std::size_t j = 0; j < cur.size(); ++j) up[j] = places.nearest(cur[j].wave.x);
    }
    // The earlier waves whose nearest is each later one, and the other way,
    // in order.
    std::vector<std::vector<std::size_t>> nearest_of_cur(cur.size()), nearest_of_old(old.size());
    if (!cur.empty())
      for (std::size_t i = 0; i < old.size(); ++i) nearest_of_cur[down[i]].push_back(i);
    if (!old.empty())
      for (std::size_t j = 0; j < cur.size(); ++j) nearest_of_old[up[j]].push_back(j);

    // Mergers: a wave that is the nearest of two or more, between them.
    for (std::size_t j = 0; j < cur.size() && !old.empty(); ++j) {
      const std::vector<std::size_t>& into = nearest_of_cur[j];
      if (into.size() < 2 || !between(cur[j].wave.x, old, into)) continue;
      cur[j].origin = Origin::merge;
      cur[j].merged = true;
      for (std::size_t i : into) {
        cur[j].from.push_back(old[i].number);
        old_taken[i] = true;
      }
      cur_taken[j] = true;
    }
    // Separations: two or more whose nearest is one merged wave, around it.
    for (std::size_t i = 0; i < old.size() && !cur.empty(); ++i) {
      if (old_taken[i] || !old[i].merged) continue;
      std::vector<std::size_t> out;
      for (std::size_t j : nearest_of_old[i])
        if (!cur_taken[j]) out.push_back(j);
      if (out.size() < 2 || !between(old[i].wave.x, cur, out)) continue;
      for (std::size_t j : out) {
        cur[j].origin = Origin::separation;
        cur[j].from = {old[i].number};
        cur_taken[j] = true;
      }
      old_taken[i] = true;
    }
    // The same wave: each the other's nearest.
    for (std::size_t j = 0; j < cur.size() && !old.empty(); ++j) {
      const std::size_t i = up[j];
      if (cur_taken[j] || old_taken[i] || down[i] != j) continue;
      continues(old[i], cur[j], elapsed);
      cur_taken[j] = old_taken[i] = true;
    }
    for (std::size_t i = 0; i < old.size(); ++i)
      if (!old_taken[i]) lost.push_back(old[i].number);
  }

  void continues(const TrackedWave& old, TrackedWave& cur, double elapsed) {
    cur.origin = Origin::continues;
    cur.from = {old.number};
    cur.merged = old.merged;
    const double moved = cur.wave.x - old.wave.x;
    const double reach = top_speed_ * elapsed + 2 * run_.segment;
    if (elapsed > 0 && (top_speed_ == 0 || std::abs(moved) <= reach)) cur.speed = moved / elapsed;
  }

  RunHeader run_;
  double top_speed_;
};

}  // namespace

std::string blow_up_message(const RunHeader& run, int timestep, const BadValue& bad) {
  return fmt::format(
      "run {} blows up at timestep {}: P{} is {}; it and the timesteps after it "
      "are not measured or drawn as waves",
      run.number, timestep, bad.particle, bad.what);
}

std::string cut_message(const RunHeader& run, int timestep, int line, std::size_t values) {
  return fmt::format(
      "the printout ends inside run {}, timestep {} (the table at line {} has {} "
      "of its {} values): that table is not measured or drawn",
      run.number, timestep, line, values, run.particles);
}

std::vector<std::string> precision_warnings(const RunAnalysis& analysis) {
  const RunHeader& run = analysis.run;
  if (run.provenance != Provenance::printout || (run.dx_exact && run.dt_exact)) return {};
  double relative = 0;
  if (!run.dx_exact && run.segment > 0) relative += printed_half_unit(kDxDecimals) / run.segment;
  if (!run.dt_exact && run.timestep > 0) relative += printed_half_unit(kDtDecimals) / run.timestep;
  double fastest = 0;
  for (const Step& step : analysis.steps)
    for (const TrackedWave& w : step.waves)
      if (w.speed) fastest = std::max(fastest, std::abs(*w.speed));
  const double error = fastest * relative;
  if (!(error > 0.0005)) return {};
  return {fmt::format(
      "run {}: DX = {:.3f} and DT = {:.5f} are as the header prints them (F5.3, F7.5); if the "
      "deck's have more digits, a speed of {:.3f} may be off by up to {:.3f}, more than the 0.001 "
      "speeds are given to, and x = i dx of P{} by up to {:.4f}: give the deck's values with --dx "
      "and --dt",
      run.number, run.segment, run.timestep, fastest, error, run.particles - 1,
      run.dx_exact ? 0.0 : (run.particles - 1) * printed_half_unit(kDxDecimals))};
}

WaveAnalyzer::WaveAnalyzer(std::vector<int> timesteps, std::function<bool(const RunHeader&)> wanted,
                           std::function<void(const std::string&)> warn)
    : timesteps_(std::move(timesteps)), wanted_(std::move(wanted)), warn_(std::move(warn)) {}

void WaveAnalyzer::begin_run(const RunHeader& run) {
  ++runs_seen;
  active_ = !wanted_ || wanted_(run);
  current_ = RunAnalysis{};
  current_.run = run;
}

void WaveAnalyzer::profile(const RunHeader& run, const Profile& profile) {
  if (!active_) return;
  RunAnalysis& a = current_;
  if (!profile.complete) {
    a.cut_timestep = profile.timestep;
    a.cut_line = profile.line;
    if (warn_) warn_(cut_message(run, profile.timestep, profile.line, profile.y.size()));
    return;
  }
  if (profile.bad && !a.blown) {
    a.blown_timestep = profile.timestep;
    a.blown = profile.bad;
    if (warn_) warn_(blow_up_message(run, profile.timestep, *profile.bad));
  }
  const bool listed = timesteps_.empty() || std::find(timesteps_.begin(), timesteps_.end(),
                                                      profile.timestep) != timesteps_.end();
  if (a.blown) {
    if (!listed) return;
    Step step;
    step.timestep = profile.timestep;
    step.time = profile.timestep * run.timestep;
    step.energy = profile.energy;
    step.blown = a.blown;
    a.steps.push_back(std::move(step));
    return;
  }
  // The criteria are the whole run's (before any blow-up): the largest |y|
  // over every printed timestep, measured or not.
  for (double y : profile.y)
    if (std::isfinite(y) && std::abs(y) > std::abs(a.largest)) {
      a.largest = y;
      a.largest_timestep = profile.timestep;
    }
  if (!listed) return;
  Step step;
  step.timestep = profile.timestep;
  step.time = profile.timestep * run.timestep;
  step.energy = profile.energy;
  // Candidates above a quarter of the largest |y| so far: the final
  // threshold is at least that, so nothing is lost.
  WaveCriteria running = run_criteria(a.largest);
  running.well_depth = 0;
  for (const Wave& wave : find_waves(profile.y, run.segment, running)) {
    TrackedWave tracked;
    tracked.wave = wave;
    step.waves.push_back(tracked);
  }
  waves_ += step.waves.size();
  if (waves_ > kMaxWaves)
    throw AnalysisError(fmt::format(
        "more than {} waves to report: choose timesteps with --timesteps or a run with --run",
        kMaxWaves));
  a.steps.push_back(std::move(step));
}

void WaveAnalyzer::end_run(const RunHeader& run) {
  if (!active_) return;
  active_ = false;
  RunAnalysis& a = current_;
  a.criteria = run_criteria(a.largest);
  Tracker tracker(run);
  for (std::size_t s = 0; s < a.steps.size(); ++s) {
    Step& step = a.steps[s];
    std::vector<TrackedWave> kept;
    for (TrackedWave& w : step.waves) {
      if (std::abs(w.wave.amplitude) < a.criteria.threshold) continue;
      if (w.wave.well && w.wave.well->depth < a.criteria.well_depth) w.wave.well.reset();
      w.number = static_cast<int>(kept.size()) + 1;
      kept.push_back(w);
    }
    step.waves = std::move(kept);
    if (s > 0 && !step.blown && !a.steps[s - 1].blown) tracker.link(a.steps[s - 1], step);
  }
  waves_ = 0;
  runs.push_back(std::move(current_));
}

RunAnalysis analyse_run(const RunSeries& run, const std::vector<int>& timesteps) {
  Series one;
  one.runs.push_back(run);
  WaveAnalyzer analyzer(timesteps, nullptr, nullptr);
  replay(one, analyzer);
  return std::move(analyzer.runs.front());
}

}  // namespace solwave::analysis
