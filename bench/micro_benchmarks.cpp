// Google Benchmark microbenchmarks: Fw.d editing (the exact path, the
// general path it replaced, a whole 10F10.5 record through PrintStatement)
// and one time step of the core (N = 510 in single precision, as the
// program; N = 10^6 in double precision, on 1 and more threads).
//
//   build/default/bench/bench_micro [--benchmark_filter=REGEX]
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "core/adams_bashforth_stepper.hpp"
#include "core/string_model.hpp"
#include "core/tension.hpp"
#include "core/worker_pool.hpp"
#include "fortran_io/edit_output.hpp"
#include "fortran_io/fixed_record.hpp"
#include "fortran_io/format.hpp"
#include "fortran_io/printer.hpp"

namespace {

using namespace solwave;

// Positions as a printout holds them: mostly small, some zero, a few large.
std::vector<float> printout_values(std::size_t count) {
  std::mt19937 random(1972);
  std::normal_distribution<float> wave(0.0f, 0.05f);
  std::vector<float> values(count);
  for (std::size_t i = 0; i < count; ++i) values[i] = i % 7 == 0 ? 0.0f : wave(random);
  return values;
}

void BM_EditF10_5_Exact(benchmark::State& state) {
  const std::vector<float> values = printout_values(4096);
  std::string record;
  std::size_t i = 0;
  for (auto _ : state) {
    record.clear();
    fio::edit_f(record, values[i++ & 4095], 10, 5, fio::Dialect::gfortran);
    benchmark::DoNotOptimize(record.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EditF10_5_Exact);

void BM_EditF10_5_General(benchmark::State& state) {
  const std::vector<float> values = printout_values(4096);
  std::string record;
  std::size_t i = 0;
  for (auto _ : state) {
    record.clear();
    fio::detail::edit_f_general(record, values[i++ & 4095], 10, 5, fio::Dialect::gfortran);
    benchmark::DoNotOptimize(record.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EditF10_5_General);

void BM_WriteF10_5(benchmark::State& state) {
  const std::vector<float> values = printout_values(4096);
  char field[64];
  std::size_t i = 0;
  for (auto _ : state) {
    fio::detail::write_f(field, values[i++ & 4095], 10, 5, fio::Dialect::gfortran);
    benchmark::DoNotOptimize(field);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_WriteF10_5);

// PRINT 2003,(Y(I),I=1,N) for N = 510: 51 records of 10F10.5, through the
// Printer's buffer to /dev/null.
void BM_Print2003_N510(benchmark::State& state) {
  const std::vector<float> y = printout_values(510);
  const fio::Format format("(10F10.5)");
  std::FILE* null = std::fopen("/dev/null", "w");
  {
    fio::Printer printer(fio::Dialect::gfortran, null);
    for (auto _ : state) {
      fio::PrintStatement print(printer, format);
      for (float value : y) print.put(value);
      print.end();
    }
  }
  std::fclose(null);
  state.SetItemsProcessed(state.iterations() * static_cast<long>(y.size()));
  state.SetBytesProcessed(state.iterations() * 51 * 101);
}
BENCHMARK(BM_Print2003_N510);

// The same table by print_10f10_5, as the printout makes it: the records
// formatted straight into the Printer's block.
void BM_Print10F10_5_N510(benchmark::State& state) {
  std::vector<float> y = printout_values(510);
  // Arg 1: the string ahead of a wave, as with DT = .0001: every other
  // position a tiny value, subnormal ones among them.
  if (state.range(0) == 1)
    for (std::size_t i = 0; i < y.size(); i += 2) y[i] = std::ldexp(y[i], -130 + int(i % 12));
  std::FILE* null = std::fopen("/dev/null", "w");
  {
    fio::Printer printer(fio::Dialect::gfortran, null);
    for (auto _ : state) fio::print_10f10_5(printer, y);
  }
  std::fclose(null);
  state.SetItemsProcessed(state.iterations() * static_cast<long>(y.size()));
  state.SetBytesProcessed(state.iterations() * 51 * 101);
}
BENCHMARK(BM_Print10F10_5_N510)->Arg(0)->Arg(1);

// One step of a string started as Figure 1 and already moving.
template <class Real>
void step_benchmark(benchmark::State& state, std::size_t particles, int threads) {
  const core::StringParameters<Real> string{Real(0.01), Real(0), Real(0), Real(0.02), Real(10)};
  core::StringModel<Real, core::LengthTension<Real>> model(
      string, core::LengthTension<Real>(Real(10), Real(0.02), Real(0.02)));
  core::StringState<Real> s(particles);
  for (std::size_t i = 1; i + 1 < particles; ++i)
    s.velocity[i] = Real(60) * std::sin(Real(0.01) * static_cast<Real>(i));
  core::WorkerPool pool(threads);
  core::AdamsBashforthStepper<Real> stepper(Real(0.0001), core::ParallelExecution(&pool));
  stepper.do_step(model, s);  // Euler's first step; the benchmark is the two-step formula
  for (auto _ : state) {
    stepper.do_step(model, s);
    benchmark::DoNotOptimize(s.position.data());
  }
  state.counters["threads_used"] = stepper.threads_used();
  state.SetItemsProcessed(state.iterations() * static_cast<long>(particles - 2));
  state.SetBytesProcessed(state.iterations() * static_cast<long>(particles - 2) * 6 *
                          static_cast<long>(sizeof(Real)));
}

void BM_Step_Float_N510(benchmark::State& state) { step_benchmark<float>(state, 510, 1); }
BENCHMARK(BM_Step_Float_N510);

void BM_Step_Double_N1e6(benchmark::State& state) {
  step_benchmark<double>(state, 1'000'000, static_cast<int>(state.range(0)));
}
BENCHMARK(BM_Step_Double_N1e6)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// What the divider allows: a step of law 1 does, per particle, one square
// root and three divisions (r/dx, (T*dy)/r, the acceleration's /m), which
// the FP unit pipelines poorly. The same four on 4096 doubles in the L1
// cache, as the stepper's AVX2 and AVX-512 copies compile them: the rate no
// step can beat on one core, whatever the memory does.
#define SOLWAVE_DIVIDE_AND_SQRT                             \
  _Pragma("omp simd") for (std::size_t i = 0; i < n; ++i) { \
    const double length = std::sqrt(x[i]);                  \
    out[i] = (((x[i] / dx) * x[i]) / length) / mass;        \
  }
[[gnu::target("avx2")]] void divide_and_sqrt_avx2(const double* x, double* out, std::size_t n,
                                                  double dx, double mass) {
  SOLWAVE_DIVIDE_AND_SQRT
}
[[gnu::target("avx512f")]] void divide_and_sqrt_avx512(const double* x, double* out, std::size_t n,
                                                       double dx, double mass) {
  SOLWAVE_DIVIDE_AND_SQRT
}
#undef SOLWAVE_DIVIDE_AND_SQRT

template <void (*divide_and_sqrt)(const double*, double*, std::size_t, double, double)>
void divider_bound(benchmark::State& state, core::VectorIsa isa) {
  if (static_cast<int>(core::widest_vector_isa()) < static_cast<int>(isa)) {
    state.SkipWithError("the processor does not run this instruction set");
    return;
  }
  std::vector<double> x(4096), out(4096);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 1.0 + 1e-3 * static_cast<double>(i);
  for (auto _ : state) {
    divide_and_sqrt(x.data(), out.data(), x.size(), 0.02, 0.01);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(x.size()));
}

void BM_DividerBound_Double(benchmark::State& state) {
  divider_bound<divide_and_sqrt_avx2>(state, core::VectorIsa::avx2);
}
BENCHMARK(BM_DividerBound_Double);
void BM_DividerBound_Double_AVX512(benchmark::State& state) {
  divider_bound<divide_and_sqrt_avx512>(state, core::VectorIsa::avx512);
}
BENCHMARK(BM_DividerBound_Double_AVX512);

}  // namespace

BENCHMARK_MAIN();
