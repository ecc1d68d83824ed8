// The wave finder's sweeps against its definition, and its time on long
// strings of many ups and downs. The definition is the walk the finder
// once did (kept here as the reference, a separate algorithm): from each
// crest to the next higher one each way for its base, and particle by
// particle to each crossing and over each well.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <vector>

#include "analysis/timeline.hpp"
#include "analysis/wave_finder.hpp"

namespace solwave::analysis {
namespace {

using Index = std::ptrdiff_t;

double walk_base(const std::vector<double>& s, Index crest) {
  const double height = s[crest];
  const Index n = static_cast<Index>(s.size());
  double left_low = height, right_low = height;
  bool left_higher = false, right_higher = false;
  for (Index j = crest - 1; j >= 0; --j) {
    if (s[j] >= height) {
      left_higher = true;
      break;
    }
    left_low = std::min(left_low, s[j]);
  }
  for (Index j = crest + 1; j < n; ++j) {
    if (s[j] > height) {
      right_higher = true;
      break;
    }
    right_low = std::min(right_low, s[j]);
  }
  if (left_higher && right_higher) return std::max(left_low, right_low);
  if (left_higher) return left_low;
  if (right_higher) return right_low;
  return std::min(left_low, right_low);
}

double walk_crossing(const std::vector<double>& s, Index crest, Index step, double level) {
  const Index n = static_cast<Index>(s.size());
  Index j = crest;
  while (j + step >= 0 && j + step < n && s[j + step] >= level) j += step;
  const Index outside = j + step;
  if (outside < 0 || outside >= n) return static_cast<double>(j);
  const double fraction = (s[j] - level) / (s[j] - s[outside]);
  return static_cast<double>(j) + static_cast<double>(step) * fraction;
}

void walk_signed(const std::vector<double>& y, double dx, const WaveCriteria& criteria, int sign,
                 std::vector<Wave>& waves) {
  std::vector<double> s(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) s[i] = std::isnan(y[i]) ? 0.0 : sign * y[i];
  const Index n = static_cast<Index>(s.size());
  for (Index i = 1; i + 1 < n; ++i) {
    const double height = s[i];
    if (!(height > s[i - 1] && height >= s[i + 1]) || !(height > 0) || height < criteria.threshold)
      continue;
    if (height - walk_base(s, i) < height / 2) continue;
    Wave wave;
    wave.particle = static_cast<int>(i);
    wave.sign = sign;
    wave.amplitude = y[i];
    const double half = height / 2;
    const double left = walk_crossing(s, i, -1, half), right = walk_crossing(s, i, +1, half);
    wave.x = (left + right) / 2 * dx;
    wave.width = (right - left) * dx;
    const double base = kBaseFraction * height;
    wave.base = (walk_crossing(s, i, +1, base) - walk_crossing(s, i, -1, base)) * dx;
    for (Index c = static_cast<Index>(std::ceil(left)); c <= static_cast<Index>(right); ++c) {
      if (c == i || c < 1 || c + 1 >= n || !(s[c] > s[c - 1] && s[c] >= s[c + 1])) continue;
      Index low = c;
      for (Index j = std::min(c, i); j <= std::max(c, i); ++j)
        if (s[j] < s[low]) low = j;
      const double depth = s[c] - s[low];
      if (depth >= criteria.well_depth && (!wave.well || depth > wave.well->depth))
        wave.well = Well{static_cast<int>(low), depth};
    }
    waves.push_back(wave);
  }
}

std::vector<Wave> walked(const std::vector<double>& y, double dx, const WaveCriteria& criteria) {
  std::vector<Wave> waves;
  walk_signed(y, dx, criteria, +1, waves);
  walk_signed(y, dx, criteria, -1, waves);
  std::stable_sort(waves.begin(), waves.end(),
                   [](const Wave& a, const Wave& b) { return a.particle < b.particle; });
  return waves;
}

void expect_same(const std::vector<Wave>& got, const std::vector<Wave>& want, int trial) {
  ASSERT_EQ(got.size(), want.size()) << "trial " << trial;
  for (std::size_t k = 0; k < got.size(); ++k) {
    SCOPED_TRACE(::testing::Message() << "trial " << trial << ", wave " << k);
    EXPECT_EQ(got[k].particle, want[k].particle);
    EXPECT_EQ(got[k].sign, want[k].sign);
    EXPECT_EQ(got[k].amplitude, want[k].amplitude);
    EXPECT_EQ(got[k].x, want[k].x);
    EXPECT_EQ(got[k].width, want[k].width);
    EXPECT_EQ(got[k].base, want[k].base);
    ASSERT_EQ(got[k].well.has_value(), want[k].well.has_value());
    if (got[k].well) {
      EXPECT_EQ(got[k].well->particle, want[k].well->particle);
      EXPECT_EQ(got[k].well->depth, want[k].well->depth);
    }
  }
}

// Strings as printouts make them: values to five decimals, so that equal
// crests, flat tops and plateaus are common, and NaN fields now and then.
// Each value is an odd count of 0.00001, so that no point is exactly half
// a crest's height: there (only there) two waves can reach into each
// other's half-height span, and the finder bounds the search for wells at
// the neighbouring crests where the walk went on (see the last test).
std::vector<double> random_string(std::mt19937& random, int n, int levels) {
  std::uniform_int_distribution<int> level(-levels, levels), kind(0, 19);
  std::vector<double> y(static_cast<std::size_t>(n));
  for (double& v : y) {
    const int k = kind(random);
    v = k == 0 ? std::numeric_limits<double>::quiet_NaN()
               : static_cast<double>(2 * (level(random) * 5000 / levels) + 1) / 1e5;
  }
  return y;
}

TEST(WaveFinderLinear, SweepsFindWhatTheWalkFinds) {
  std::mt19937 random(20261219);
  std::uniform_int_distribution<int> length(0, 60), coarse(1, 8);
  for (int trial = 0; trial < 20000; ++trial) {
    const std::vector<double> y = random_string(random, length(random), coarse(random));
    for (double largest : {0.0, 0.4, 1.0}) {
      const WaveCriteria criteria = run_criteria(largest);
      expect_same(find_waves(y, 0.02, criteria), walked(y, 0.02, criteria), trial);
      if (::testing::Test::HasFailure()) {
        for (double v : y) std::printf("%g ", v);
        std::printf("\n");
        return;
      }
    }
  }
}

TEST(WaveFinderLinear, SmoothStringsAsTheWalkToo) {
  // Humps of random heights and widths, the case of the report's strings.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<double> y(301, 0.0);
    const int humps = 1 + static_cast<int>(u(random) * 6);
    for (int h = 0; h < humps; ++h) {
      const double centre = u(random) * 300, sigma = 2 + u(random) * 20,
                   height = (u(random) - 0.3) * 2;
      for (std::size_t i = 1; i + 1 < y.size(); ++i)
        y[i] += height * std::exp(-std::pow((i - centre) / sigma, 2) / 2);
    }
    for (double& v : y) v = std::round(v * 1e5) / 1e5;
    const WaveCriteria criteria = run_criteria(0.3);
    expect_same(find_waves(y, 0.02, criteria), walked(y, 0.02, criteria), trial);
    if (::testing::Test::HasFailure()) return;
  }
}

// The worst cases of the walk: ups and downs all along a long string
// (alternating velocities), one tall crest among many, and crests exactly
// twice their dips (each wave's half-height span then reaches the others).
std::vector<std::vector<double>> hard_strings(int n) {
  std::vector<double> zigzag(static_cast<std::size_t>(n)), rising(zigzag.size()),
      ties(zigzag.size());
  for (int i = 0; i < n; ++i) {
    zigzag[static_cast<std::size_t>(i)] = (i % 2 ? 0.3 : -0.3) + 1e-6 * i;
    rising[static_cast<std::size_t>(i)] = (i % 2 ? 0.5 : 0.4) + (i == n / 2 ? 1 : 0);
    ties[static_cast<std::size_t>(i)] = i % 2 ? 1.0 : 0.5;
  }
  return {zigzag, rising, ties};
}

TEST(WaveFinderLinear, TimeGrowsLinearlyWithTheString) {
  // A bound, not a benchmark: 200,000 particles measured in well under the
  // ceiling here (0.2 s on a loaded machine of two cores), where the walk
  // took 15 s for the zig-zag and minutes for the exact halves.
  for (std::size_t kind = 0; kind < 3; ++kind) {
    auto seconds = [&](int n) {
      const std::vector<double> y = hard_strings(n)[kind];
      double best = 1e9;
      for (int repeat = 0; repeat < 3; ++repeat) {
        const auto start = std::chrono::steady_clock::now();
        const std::vector<Wave> waves = find_waves(y, 0.02, run_criteria(0.6));
        EXPECT_FALSE(waves.empty());
        best = std::min(
            best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      }
      return best;
    };
    const double small = seconds(20000), large = seconds(200000);
    const char* names[] = {"zig-zag", "one crest over ripples", "exact-half"};
    std::printf("measured: %s strings of 20,000 and 200,000 particles: %.4f s and %.4f s\n",
                names[kind], small, large);
    EXPECT_LT(large, 3.0);
  }
}

TEST(WaveFinderLinear, ExactHalvesBoundTheWellsAtTheNeighbouringCrests) {
  // Crests of 1 with dips of exactly 0.5 between: each crest's base is half
  // its height, so each is a wave, and each wave's half-height span is the
  // whole string. Its wells are sought up to the neighbouring crests only.
  std::vector<double> y = {0, 1, 0.5, 1, 0.25, 1, 0};
  const std::vector<Wave> waves = find_waves(y, 1, run_criteria(1));
  ASSERT_EQ(waves.size(), 3u);
  ASSERT_TRUE(waves[0].well.has_value());
  EXPECT_EQ(waves[0].well->particle, 2);
  ASSERT_TRUE(waves[1].well.has_value());
  EXPECT_EQ(waves[1].well->particle, 2);
  EXPECT_FALSE(waves[2].well.has_value());
}

TEST(WaveFinderLinear, FollowingManyWavesIsNotQuadratic) {
  // A string of many separate humps, one fewer at the next printed
  // timestep, so that every wave is matched by its nearest: 100,000 waves
  // within a ceiling that the search of every wave for every wave (10^10
  // distances) would pass many times over.
  auto seconds = [](int humps) {
    RunSeries run;
    run.particles = 4 * humps + 1;
    run.timestep = 0.001;
    run.segment = 0.02;
    run.mass = 0.01;
    run.reference_tension = 10;
    for (int k = 0; k < 2; ++k) {
      Snapshot s;
      s.timestep = k;
      s.y.assign(static_cast<std::size_t>(run.particles), 0.0);
      for (int h = 0; h < humps - k; ++h) s.y[static_cast<std::size_t>(4 * h + 2)] = 1.0;
      run.snapshots.push_back(std::move(s));
    }
    const auto start = std::chrono::steady_clock::now();
    const RunAnalysis a = analyse_run(run);
    const double took =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(a.steps.back().waves.size(), static_cast<std::size_t>(humps - 1));
    // The last two waves' nearest is the last one left: their merger.
    EXPECT_EQ(a.steps.back().waves.back().origin, Origin::merge);
    return took;
  };
  const double small = seconds(10000), large = seconds(100000);
  std::printf("measured: following 10,000 and 100,000 waves: %.4f s and %.4f s\n", small, large);
  EXPECT_LT(large, 5.0);
}

}  // namespace
}  // namespace solwave::analysis
