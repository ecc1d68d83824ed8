// The stepper's fast paths change no number: a step of the fused loop
// (blocks of pulls, positions into a second array; in SSE2, and in AVX2 and
// AVX-512 where the processor has them, each in turn) is bit for bit the
// step of eqs. (2.2)-(2.3) as written (all accelerations first, then the
// update, in SSE2 under SerialExecution), NaNs included
// except for the sign of law 2's (see first_difference); a long string
// stepped on several threads is bit for bit the string stepped on one, for
// both tension formulas and both precisions, NaNs and their signs
// included (the same loop on every thread); and ParallelExecution cuts a
// string into the parts it should. No timing here: bench/ measures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "core/simulate.hpp"
#include "core/adams_bashforth_stepper.hpp"
#include "core/execution.hpp"
#include "core/string_model.hpp"
#include "core/tension.hpp"
#include "core/worker_pool.hpp"
#include "support/required_isa.hpp"

namespace solwave::core {
namespace {

// A model that hides its per-particle dynamics, so that the stepper takes
// its plain path: model.accelerations() over the whole string, then the
// update loop.
template <class Model>
struct WholeStringModel {
  static constexpr bool vectorisable = Model::vectorisable;
  Model& model;
  template <class Real>
  void accelerations(const std::vector<Real>& y, const std::vector<Real>& v, std::vector<Real>& a) {
    model.accelerations(y, v, a);
  }
};

// "" when a and b hold the same bits, else where they first differ. With
// any_nan, a NaN matches any NaN: for a tension formula that can make NaNs
// of either sign (law 2, loops.hpp), which of two NaNs an operation returns
// depends on the order the compiler gives its operands, and two different
// loops (the fused and the plain) may be given different orders, as under
// the sanitizers. Which sign the printout shows is checked where it counts,
// against libf2c: tests/golden and tests/crosscheck.
template <class Real>
std::string first_difference(const std::vector<Real>& a, const std::vector<Real>& b,
                             bool any_nan = false) {
  if (a.size() != b.size()) return "sizes differ";
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::memcmp(&a[i], &b[i], sizeof(Real)) != 0 &&
        !(any_nan && std::isnan(a[i]) && std::isnan(b[i])))
      return "[" + std::to_string(i) + "]: " + std::to_string(a[i]) + " vs " +
             std::to_string(b[i]) + (std::signbit(a[i]) != std::signbit(b[i]) ? " (signs)" : "");
  return "";
}

template <class Real>
::testing::AssertionResult same_state(const StringState<Real>& a, const StringState<Real>& b,
                                      bool any_nan = false) {
  if (a.timestep != b.timestep) return ::testing::AssertionFailure() << "timestep";
  const std::pair<const char*, std::string> arrays[] = {
      {"position", first_difference(a.position, b.position, any_nan)},
      {"velocity", first_difference(a.velocity, b.velocity, any_nan)},
      {"previous acceleration",
       first_difference(a.previous_acceleration, b.previous_acceleration, any_nan)}};
  for (const auto& [name, difference] : arrays)
    if (!difference.empty()) return ::testing::AssertionFailure() << name << difference;
  return ::testing::AssertionSuccess();
}

// A run of the report's string with n particles, Figure 1's velocities at
// both ends and a bump in the middle. Stable or not, as asked.
template <class Real>
RunSetup<Real> long_run(int particles, int tension_formula, Real eps, Real dt, long steps) {
  RunSetup<Real> run;
  run.particles = particles;
  run.string = {Real(0.01), Real(9.8), Real(0.05), Real(0.02), Real(10)};
  run.tension_formula = tension_formula;
  run.eps = eps;
  run.timestep = dt;
  run.timesteps = steps;
  run.print_interval = steps;
  run.initial_velocity.assign(static_cast<std::size_t>(particles), Real(0));
  for (int i = 1; i <= 6; ++i) {
    run.initial_velocity[i] = Real(70 - 10 * i);
    run.initial_velocity[particles - 1 - i] = Real(-10 * i);
    run.initial_velocity[particles / 2 + i] = Real(7 * i);
  }
  return run;
}

template <class Real>
long nans(const StringState<Real>& state) {
  long count = 0;
  for (Real y : state.position) count += std::isnan(y) ? 1 : 0;
  return count;
}

// Returns how many positions ended as NaN.
template <class Real, class Tension>
long expect_fused_is_plain(const RunSetup<Real>& run, Tension tension) {
  StringModel<Real, Tension> fused_model(run.string, tension), plain_model(run.string, tension);
  WholeStringModel<StringModel<Real, Tension>> whole{plain_model};
  StringState<Real> fused = initial_state(run), plain = initial_state(run);
  AdamsBashforthStepper<Real> fused_stepper(run.timestep);
  AdamsBashforthStepper<Real, SerialExecution> plain_stepper(run.timestep);
  const bool any_nan = !Tension::one_nan;
  for (long k = 0; k < run.timesteps; ++k) {
    fused_stepper.do_step(fused_model, fused);
    plain_stepper.do_step(whole, plain);
    EXPECT_TRUE(same_state(fused, plain, any_nan))
        << "after step " << k + 1 << ", " << (sizeof(Real) == 4 ? "float" : "double") << ", law "
        << run.tension_formula;
    if (!same_state(fused, plain, any_nan)) break;
  }
  return nans(fused);
}

// The tests of each copy of the vectorised loops (loops.hpp): the loops
// limited to it, the limit lifted after; a copy the processor lacks is
// skipped, saying so (a failure where SOLWAVE_REQUIRE_ISA names it).
class VectorCopy : public ::testing::TestWithParam<VectorIsa> {
 protected:
  void SetUp() override {
    SOLWAVE_SKIP_WITHOUT_ISA(vector_isa_name(GetParam()),
                             static_cast<int>(GetParam()) <= static_cast<int>(widest_vector_isa()));
    limit_vector_isa(GetParam());
    ASSERT_EQ(vector_isa(), GetParam());
  }
  void TearDown() override { limit_vector_isa(VectorIsa::avx512); }
};

INSTANTIATE_TEST_SUITE_P(FusedStep, VectorCopy,
                         ::testing::Values(VectorIsa::sse2, VectorIsa::avx2, VectorIsa::avx512),
                         [](const ::testing::TestParamInfo<VectorIsa>& info) {
                           return std::string(vector_isa_name(info.param));
                         });

TEST_P(VectorCopy, IsThePlainStepBitForBit) {
  {
    // Stable runs, and runs that blow up to Inf and NaN (dt too long).
    for (double dt : {0.0005, 0.004}) {
      const bool to_nan = dt > 0.001;
      const auto dt_float = static_cast<float>(dt);
      EXPECT_EQ(expect_fused_is_plain(long_run<float>(1501, 1, 0.1f, dt_float, 300),
                                      LengthTension<float>(10.0f, 0.1f, 0.02f)) > 0,
                to_nan);
      EXPECT_EQ(expect_fused_is_plain(long_run<float>(1501, 2, 0.1f, dt_float, 300),
                                      SlopeTension<float>(10.0f, 0.1f, 0.02f)) > 0,
                to_nan);
      expect_fused_is_plain(long_run<double>(1501, 1, 0.1, dt, 300),
                            LengthTension<double>(10.0, 0.1, 0.02));
      expect_fused_is_plain(long_run<double>(1501, 2, 0.1, dt, 300),
                            SlopeTension<double>(10.0, 0.1, 0.02));
    }
  }
}

TEST_P(VectorCopy, ShortStringsAndTheEdgesOfBlocks) {
  // 512 free particles make one block of the fused loop; 513 two. Lengths
  // that leave every remainder of a vector of 4, 8 and 16 floats.
  {
    for (int n : {14, 17, 18, 19, 20, 21, 22,  23,  24,  25,   26,   27,
                  28, 29, 30, 31, 32, 33, 513, 514, 515, 1025, 1026, 1027})
      expect_fused_is_plain(long_run<float>(n, 1, 0.02f, 0.001f, 20),
                            LengthTension<float>(10.0f, 0.02f, 0.02f));
    for (int n : {14, 15, 16, 17, 18, 19, 20, 21, 22})
      expect_fused_is_plain(long_run<double>(n, 1, 0.02, 0.001, 20),
                            LengthTension<double>(10.0, 0.02, 0.02));
  }
  for (int n : {0, 1, 2, 3}) {  // at most one free particle
    core::RunSetup<float> run = long_run<float>(14, 1, 0.02f, 0.001f, 3);
    run.particles = n;
    run.initial_velocity.assign(static_cast<std::size_t>(n), 60.0f);
    const StringState<float> state = simulate(run, {});
    ASSERT_EQ(state.particles(), static_cast<std::size_t>(n));
    for (std::size_t i = 0; i < state.particles(); ++i)
      EXPECT_EQ(state.position[i] != 0.0f, i == 1 && n == 3) << n << " " << i;
  }
}

template <class Real>
void expect_threads_change_nothing(const RunSetup<Real>& run, bool to_nan) {
  const StringState<Real> one = simulate(run, {}, nullptr, 1);
  bool moved = false;
  for (Real y : one.position) moved = moved || y != Real(0);
  EXPECT_TRUE(moved);
  EXPECT_EQ(nans(one) > 0, to_nan);
  for (int threads : {2, 3, 4, 7}) {
    const StringState<Real> many = simulate(run, {}, nullptr, threads);
    EXPECT_TRUE(same_state(one, many)) << threads << " threads";
  }
}

TEST(Threads, ResultsAreThoseOfOneThread) {
  // 7 threads of at least kParticlesPerThread particles each, and an odd
  // number of particles, so that the last part is short.
  const int n = static_cast<int>(7 * kParticlesPerThread) + 1001;
  expect_threads_change_nothing(long_run<double>(n, 1, 0.1, 0.0005, 40), false);
  expect_threads_change_nothing(long_run<double>(n, 2, 0.1, 0.0005, 40), false);
  expect_threads_change_nothing(long_run<float>(n, 1, 0.1f, 0.004f, 200), true);
  expect_threads_change_nothing(long_run<float>(n, 2, 0.1f, 0.004f, 200), true);
}

TEST(Threads, AStepUsesThemOnlyForALongString) {
  const StringParameters<double> string{0.01, 0.0, 0.0, 0.02, 10.0};
  StringModel<double, LengthTension<double>> model(string, LengthTension<double>(10.0, 0.0, 0.02));
  WorkerPool pool(4);
  AdamsBashforthStepper<double> stepper(0.001, ParallelExecution(&pool));
  StringState<double> short_string(510), long_string(4 * kParticlesPerThread + 2);
  stepper.do_step(model, short_string);
  EXPECT_EQ(stepper.threads_used(), 1);
  stepper.do_step(model, long_string);
  EXPECT_EQ(stepper.threads_used(), 4);
}

// The parts ParallelExecution cuts P_first .. P_{last-1} into: contiguous,
// in order, covering the range once, cut at multiples of 64 particles (whole
// cache lines of every array), one per thread of the pool with at least
// kParticlesPerThread particles each, and one part for a short string.
TEST(Execution, PartsAreContiguousWholeCacheLinesOnePerThread) {
  WorkerPool pool(4);
  ParallelExecution execution(&pool);
  struct Part {
    std::size_t lo = 0, hi = 0;
    int runs = 0;
  };
  const std::size_t lengths[] = {510, 2 * kParticlesPerThread - 1, 2 * kParticlesPerThread + 5,
                                 3 * kParticlesPerThread + 999, 9 * kParticlesPerThread + 77};
  for (const std::size_t free : lengths) {
    SCOPED_TRACE(free);
    const std::size_t first = 1, last = first + free;
    const std::size_t expected =
        std::max<std::size_t>(1, std::min<std::size_t>(4, free / kParticlesPerThread));
    ASSERT_EQ(execution.parts(free), expected);
    std::vector<Part> parts(expected);
    execution.run<false>(first, last, [&](std::size_t part, std::size_t lo, std::size_t hi) {
      parts.at(part).lo = lo, parts.at(part).hi = hi, ++parts.at(part).runs;
    });
    EXPECT_EQ(execution.threads_used(), static_cast<int>(expected));
    EXPECT_EQ(parts.front().lo, first);
    EXPECT_EQ(parts.back().hi, last);
    for (std::size_t t = 0; t < expected; ++t) {
      EXPECT_EQ(parts[t].runs, 1) << t;
      EXPECT_LT(parts[t].lo, parts[t].hi) << t;
      if (t + 1 < expected) {
        EXPECT_EQ(parts[t].hi, parts[t + 1].lo) << t;
        EXPECT_EQ(parts[t].hi % 64, 0u) << t;
      }
    }
  }
  SerialExecution serial;
  int calls = 0;
  serial.run<true>(1, 5 * kParticlesPerThread,
                   [&](std::size_t part, std::size_t lo, std::size_t hi) {
                     EXPECT_EQ(part, 0u);
                     EXPECT_EQ(lo, 1u);
                     EXPECT_EQ(hi, 5 * kParticlesPerThread);
                     ++calls;
                   });
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(serial.threads_used(), 1);
}

// The plain path's update (a model with only accelerations()) runs under the
// execution policy too: on a long string, on threads and in the widest copy
// of the vectorised loops, it is bit for bit the serial SSE2 update.
template <class Real, class Tension>
void expect_plain_on_threads_is_serial(const RunSetup<Real>& run, Tension tension) {
  StringModel<Real, Tension> threaded_model(run.string, tension), serial_model(run.string, tension);
  WholeStringModel<StringModel<Real, Tension>> threaded_whole{threaded_model},
      serial_whole{serial_model};
  StringState<Real> threaded = initial_state(run), serial = initial_state(run);
  WorkerPool pool(3);
  AdamsBashforthStepper<Real> threaded_stepper(run.timestep, ParallelExecution(&pool));
  AdamsBashforthStepper<Real, SerialExecution> serial_stepper(run.timestep);
  for (long k = 0; k < run.timesteps; ++k) {
    threaded_stepper.do_step(threaded_whole, threaded);
    serial_stepper.do_step(serial_whole, serial);
    ASSERT_EQ(threaded_stepper.threads_used(), 3);
    ASSERT_TRUE(same_state(threaded, serial)) << "after step " << k + 1;
  }
}

TEST(Execution, PlainStepOnThreadsIsTheSerialOne) {
  const int n = static_cast<int>(3 * kParticlesPerThread) + 333;
  expect_plain_on_threads_is_serial(long_run<float>(n, 1, 0.1f, 0.004f, 60),
                                    LengthTension<float>(10.0f, 0.1f, 0.02f));
  expect_plain_on_threads_is_serial(long_run<float>(n, 2, 0.1f, 0.004f, 60),
                                    SlopeTension<float>(10.0f, 0.1f, 0.02f));
  expect_plain_on_threads_is_serial(long_run<double>(n, 1, 0.1, 0.0005, 20),
                                    LengthTension<double>(10.0, 0.1, 0.02));
}

TEST(WorkerPool, RunsEveryTaskOnceAndWaitsForAll) {
  for (int threads : {1, 2, 5}) {
    WorkerPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    std::vector<int> runs(static_cast<std::size_t>(threads), 0);
    for (int round = 0; round < 1000; ++round) {
      auto task = [&](int t) { ++runs[static_cast<std::size_t>(t)]; };
      pool.run(task);
    }
    for (int count : runs) EXPECT_EQ(count, 1000);
  }
}

}  // namespace
}  // namespace solwave::core
