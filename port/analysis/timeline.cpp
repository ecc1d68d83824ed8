#include "analysis/timeline.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace solwave::analysis {

double linear_wave_speed(const RunSeries& run) {
  if (!(run.mass > 0) || !(run.reference_tension > 0) || !(run.segment > 0)) return 0;
  return std::sqrt(run.reference_tension * run.segment / run.mass);
}

namespace {

std::size_t nearest(const std::vector<TrackedWave>& waves, double x) {
  std::size_t best = 0;
  for (std::size_t j = 1; j < waves.size(); ++j)
    if (std::abs(waves[j].wave.x - x) < std::abs(waves[best].wave.x - x)) best = j;
  return best;
}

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
  Tracker(const RunSeries& run) : run_(run), top_speed_(3 * linear_wave_speed(run)) {}

  // Links the waves of `now` to those of `before`, dt_k apart in time.
  void link(const Step& before, Step& now) {
    const auto& old = before.waves;
    auto& cur = now.waves;
    const double elapsed = now.time - before.time;
    if (old.size() == cur.size()) {
      for (std::size_t i = 0; i < cur.size(); ++i) continues(old[i], cur[i], elapsed);
      return;
    }
    std::vector<bool> old_taken(old.size(), false), cur_taken(cur.size(), false);
    std::vector<std::size_t> down(old.size()), up(cur.size());
    if (!cur.empty())
      for (std::size_t i = 0; i < old.size(); ++i) down[i] = nearest(cur, old[i].wave.x);
    if (!old.empty())
      for (std::size_t j = 0; j < cur.size(); ++j) up[j] = nearest(old, cur[j].wave.x);

    // Mergers: a wave that is the nearest of two or more, between them.
    for (std::size_t j = 0; j < cur.size() && !old.empty(); ++j) {
      std::vector<std::size_t> into;
      for (std::size_t i = 0; i < old.size(); ++i)
        if (down[i] == j) into.push_back(i);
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
      for (std::size_t j = 0; j < cur.size(); ++j)
        if (up[j] == i && !cur_taken[j]) out.push_back(j);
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
      if (!old_taken[i]) now.lost.push_back(old[i].number);
  }

 private:
  void continues(const TrackedWave& old, TrackedWave& cur, double elapsed) {
    cur.origin = Origin::continues;
    cur.from = {old.number};
    cur.merged = old.merged;
    const double moved = cur.wave.x - old.wave.x;
    const double reach = top_speed_ * elapsed + 2 * run_.segment;
    if (elapsed > 0 && (top_speed_ == 0 || std::abs(moved) <= reach)) cur.speed = moved / elapsed;
  }

  const RunSeries& run_;
  double top_speed_;
};

}  // namespace

RunAnalysis analyse_run(const RunSeries& run, const std::vector<int>& timesteps) {
  RunAnalysis analysis;
  analysis.run = &run;
  for (const Snapshot& snapshot : run.snapshots)
    for (double y : snapshot.y)
      if (std::isfinite(y) && std::abs(y) > std::abs(analysis.largest)) {
        analysis.largest = y;
        analysis.largest_timestep = snapshot.timestep;
      }
  analysis.criteria = run_criteria(analysis.largest);

  Tracker tracker(run);
  for (const Snapshot& snapshot : run.snapshots) {
    if (!timesteps.empty() &&
        std::find(timesteps.begin(), timesteps.end(), snapshot.timestep) == timesteps.end())
      continue;
    Step step;
    step.timestep = snapshot.timestep;
    step.time = snapshot.timestep * run.timestep;
    step.energy = snapshot.energy;
    int number = 0;
    for (const Wave& wave : find_waves(snapshot.y, run.segment, analysis.criteria)) {
      TrackedWave tracked;
      tracked.wave = wave;
      tracked.number = ++number;
      step.waves.push_back(tracked);
    }
    if (!analysis.steps.empty()) tracker.link(analysis.steps.back(), step);
    analysis.steps.push_back(std::move(step));
  }
  return analysis;
}

}  // namespace solwave::analysis
