#include "analysis/wave_finder.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace solwave::analysis {

WaveCriteria run_criteria(double largest) {
  WaveCriteria criteria;
  criteria.threshold = kThresholdFraction * std::abs(largest);
  criteria.well_depth = kWellFraction * std::abs(largest);
  return criteria;
}

namespace {

using Index = std::ptrdiff_t;

// Every pass below is linear in N, or N log N for the crossings: a string
// of 100,000 particles with as many ups and downs is measured in a few
// milliseconds a timestep (a walk from each crest to the next higher one
// took seconds).

// A crest's base: the highest of the lowest points on the ways to a higher
// crest (on the left, an equal one counts as higher, so that of two equal
// crests one is the other's). The highest crest of all has the string's
// lowest point as its base. Found for every particle at once by two sweeps
// with a stack of the particles not yet passed by a higher one, each
// carrying the lowest point between it and the one below it on the stack.
struct Sides {
  std::vector<double> low;   // the lowest point on the way to a higher one
  std::vector<char> higher;  // whether there is a higher one that way
};

// The buffers of a sweep, kept from one timestep to the next: a fresh
// allocation of arrays of N each time costs more in page faults than the
// sweeps themselves.
struct Buffers {
  std::vector<double> s, gap;
  std::vector<Index> stack;
  Sides left, right;
};
Buffers& buffers() {
  thread_local Buffers b;
  return b;
}

void sweep_left(const std::vector<double>& s, Sides& left) {
  const Index n = static_cast<Index>(s.size());
  left.low.resize(s.size());
  left.higher.resize(s.size());
  std::vector<Index>& stack = buffers().stack;
  stack.clear();
  std::vector<double>& gap = buffers().gap;  // lowest of (the entry below, this]
  gap.resize(s.size());
  for (Index i = 0; i < n; ++i) {
    double low = s[i];
    while (!stack.empty() && s[stack.back()] < s[i]) {
      low = std::min(low, gap[stack.back()]);
      stack.pop_back();
    }
    left.higher[i] = !stack.empty();
    left.low[i] = gap[i] = low;
    stack.push_back(i);
  }
}

void sweep_right(const std::vector<double>& s, Sides& right) {
  const Index n = static_cast<Index>(s.size());
  right.low.resize(s.size());
  right.higher.resize(s.size());
  std::vector<Index>& stack = buffers().stack;
  stack.clear();
  std::vector<double>& gap = buffers().gap;
  gap.resize(s.size());
  for (Index i = n - 1; i >= 0; --i) {
    double low = s[i];
    while (!stack.empty() && s[stack.back()] <= s[i]) {  // only a higher one on the right
      low = std::min(low, gap[stack.back()]);
      stack.pop_back();
    }
    right.higher[i] = !stack.empty();
    right.low[i] = gap[i] = low;
    stack.push_back(i);
  }
}

double crest_base(const Sides& left, const Sides& right, Index crest) {
  const bool l = left.higher[crest], r = right.higher[crest];
  if (l && r) return std::max(left.low[crest], right.low[crest]);
  if (l) return left.low[crest];
  if (r) return right.low[crest];
  return std::min(left.low[crest], right.low[crest]);
}

// Where s falls below a level walking from a crest one way: the nearest
// particle that way below it, found by binary search in a stack of the
// lowest points seen so far (sweeping towards the crest, each particle on
// the stack is lower than every particle after it, so the nearest one below
// the level is the last one on the stack that is).
struct Query {
  Index crest;
  double level;
  Index below = -1;  // the nearest particle that way under level; -1 none
};

void nearest_below(const std::vector<double>& s, std::vector<Query>& queries, bool leftward) {
  // queries are sorted by crest; a leftward query at crest i needs the
  // particles before i, so the sweep runs left to right, and the other way
  // for rightward queries.
  const Index n = static_cast<Index>(s.size());
  std::vector<Index> stack;  // indices, their s strictly rising to the top
  std::size_t q = leftward ? 0 : queries.size();
  auto answer = [&](Query& query) {
    const auto first_not_below = std::partition_point(stack.begin(), stack.end(),
                                                      [&](Index j) { return s[j] < query.level; });
    query.below = first_not_below == stack.begin() ? -1 : *(first_not_below - 1);
  };
  for (Index k = 0; k < n; ++k) {
    const Index i = leftward ? k : n - 1 - k;
    if (leftward)
      for (; q < queries.size() && queries[q].crest == i; ++q) answer(queries[q]);
    else
      for (; q > 0 && queries[q - 1].crest == i; --q) answer(queries[q - 1]);
    while (!stack.empty() && s[stack.back()] >= s[i]) stack.pop_back();
    stack.push_back(i);
  }
}

// The crossing's index, fractional, linearly between the last particle at
// or above the level and the first below it (the string's end if none is).
double crossing(const std::vector<double>& s, Index below, Index step, double level) {
  const Index n = static_cast<Index>(s.size());
  if (below < 0) return step < 0 ? 0.0 : static_cast<double>(n - 1);
  const Index j = below - step;
  const double fraction = (s[j] - level) / (s[j] - s[below]);
  return static_cast<double>(j) + static_cast<double>(step) * fraction;
}

// The deepest well in the peak of the crest at i: every other crest c from
// first to last, and the lowest point between it and i (the first of equal
// lowest points); of equal depths the leftmost crest's.
void deepest_well(const std::vector<double>& s, Index i, Index first, Index last,
                  const WaveCriteria& criteria, Wave& wave) {
  const Index n = static_cast<Index>(s.size());
  auto is_crest = [&](Index c) {
    return c != i && c >= 1 && c + 1 < n && s[c] > s[c - 1] && s[c] >= s[c + 1];
  };
  auto consider = [&](Index c, Index low) {
    const double depth = s[c] - s[low];
    if (depth >= criteria.well_depth && (!wave.well || depth > wave.well->depth))
      wave.well = Well{static_cast<int>(low), depth};
  };
  // Left of i, walking out from it: the lowest of [c, i], the leftmost of
  // equals; considered from the leftmost crest on.
  std::vector<std::pair<Index, Index>> left;  // (crest, its low)
  Index low = i;
  for (Index c = i - 1; c >= first; --c) {
    if (s[c] <= s[low]) low = c;
    if (is_crest(c)) left.emplace_back(c, low);
  }
  for (auto it = left.rbegin(); it != left.rend(); ++it) consider(it->first, it->second);
  // Right of i: the lowest of [i, c), the leftmost of equals, unless c
  // itself is no higher.
  low = i;
  for (Index c = i + 1; c <= last; ++c) {
    if (is_crest(c)) consider(c, s[low] < s[c] ? low : c);
    if (s[c] < s[low]) low = c;
  }
}

// The waves of one sign: the crests of s = sign * y.
void find_signed(std::span<const double> y, double dx, const WaveCriteria& criteria, int sign,
                 std::vector<Wave>& waves) {
  std::vector<double>& s = buffers().s;
  s.resize(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) s[i] = std::isnan(y[i]) ? 0.0 : sign * y[i];
  const Index n = static_cast<Index>(s.size());
  Sides& left = buffers().left;
  Sides& right = buffers().right;
  sweep_left(s, left);
  sweep_right(s, right);

  // Candidates: crests whose base is at least half their height below them,
  // whatever the threshold; the waves are those of them above it.
  std::vector<Index> candidates, chosen;
  for (Index i = 1; i + 1 < n; ++i) {
    const double height = s[i];
    if (!(height > s[i - 1] && height >= s[i + 1]) || !(height > 0)) continue;
    if (height - crest_base(left, right, i) < height / 2) continue;  // a crest in another's peak
    candidates.push_back(i);
    if (height >= criteria.threshold) chosen.push_back(i);
  }
  if (chosen.empty()) return;

  // The crossings at half height and at the base's level, both ways.
  std::vector<Query> leftward, rightward;
  for (Index i : chosen)
    for (double level : {s[i] / 2, kBaseFraction * s[i]}) {
      leftward.push_back({i, level});
      rightward.push_back({i, level});
    }
  nearest_below(s, leftward, true);
  nearest_below(s, rightward, false);

  std::size_t next_candidate = 0;
  for (std::size_t w = 0; w < chosen.size(); ++w) {
    const Index i = chosen[w];
    const Query* l = &leftward[2 * w];
    const Query* r = &rightward[2 * w];
    Wave wave;
    wave.particle = static_cast<int>(i);
    wave.sign = sign;
    wave.amplitude = y[i];
    const double half = s[i] / 2, base = kBaseFraction * s[i];
    const double left_half = crossing(s, l[0].below, -1, half);
    const double right_half = crossing(s, r[0].below, +1, half);
    wave.x = (left_half + right_half) / 2 * dx;
    wave.width = (right_half - left_half) * dx;
    wave.base = (crossing(s, r[1].below, +1, base) - crossing(s, l[1].below, -1, base)) * dx;

    // Wells: the other crests within the half-height span, up to the
    // neighbouring candidates. Two candidates are never in each other's
    // span unless a point lies exactly at half a crest's height; there
    // the neighbours bound the walk, so that every particle is walked at
    // most twice.
    while (next_candidate < candidates.size() && candidates[next_candidate] <= i) ++next_candidate;
    const Index before = next_candidate >= 2 ? candidates[next_candidate - 2] : 0;
    const Index after = next_candidate < candidates.size() ? candidates[next_candidate] : n - 1;
    const Index first = std::max(static_cast<Index>(std::ceil(left_half)), before);
    const Index last = std::min(static_cast<Index>(right_half), after);
    deepest_well(s, i, first, last, criteria, wave);
    waves.push_back(wave);
  }
}

}  // namespace

std::vector<Wave> find_waves(std::span<const double> y, double dx, const WaveCriteria& criteria) {
  std::vector<Wave> waves;
  find_signed(y, dx, criteria, +1, waves);
  find_signed(y, dx, criteria, -1, waves);
  std::stable_sort(waves.begin(), waves.end(),
                   [](const Wave& a, const Wave& b) { return a.particle < b.particle; });
  return waves;
}

}  // namespace solwave::analysis
