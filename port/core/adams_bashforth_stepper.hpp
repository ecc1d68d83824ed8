// The time stepping of the report, eqs. (2.2)-(2.3), for the free particles
// P_1 .. P_{N-2} (P_0 and P_{N-1} are fixed):
//
//   v_{i,1}   = v_{i,0} + dt a_{i,0}                          (k = 0)
//   v_{i,k+1} = v_{i,k} + dt (3/2 a_{i,k} - 1/2 a_{i,k-1})    (k >= 1)
//   y_{i,k+1} = y_{i,k} + dt/2 (v_{i,k+1} + v_{i,k})
//
// The velocity by the two-step Adams-Bashforth formula, started by Euler's,
// the position by the trapezoidal rule: the report's "special formulas".
//
// The stepper says what a step computes, and nothing of how its loops run:
// it asks the model for the accelerations a_{i,k} (string_model.hpp) and
// keeps them as the state's previous accelerations for the next step; the
// model says whether its loops may be vectorised (loops.hpp), and the
// stepper's follow. Threads, parts and the copy of the loops for the
// processor's vectors are the execution policy's (execution.hpp); none of
// it changes a number.
//
// Per particle this is the program's statements 155/165 and 175 with the
// same REAL operations in the same order: V(I,1)+DT*A(I,2), or
// V(I,1)+DT*(1.5*A(I,2)-0.5*A(I,1)), then Y(I)+DT2*(V(I,2)+V(I,1)),
// written once (update_particles) for both ways a step gets its
// accelerations:
//   - With a model that offers its per-particle dynamics (StringModel), a
//     step is one pass over the string in blocks of a few hundred
//     particles: the block's segment pulls into a small buffer that stays
//     in the L1 cache, then each particle's acceleration, velocity and
//     position. The new positions go to a second array (the pulls of the
//     next block still need the old ones), swapped in after the step; the
//     acceleration overwrites the previous one in place. A long string is
//     then read and written once a step, not three times. A part of the
//     string reads its neighbours' old positions at its ends and writes
//     only its own particles.
//   - A model with only accelerations() (a test's scripted one) is stepped
//     as eqs. (2.2)-(2.3) read: all accelerations, then the update.
// Which formula of (2.2) a step takes is chosen once per block (or part),
// outside the per-particle loop, so that the loop is the program's
// statements and nothing else: the compiler then orders the operands of
// the scalar loops as it orders the f2c build's (loops.hpp).
#pragma once

#include <algorithm>
#include <cstddef>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/execution.hpp"
#include "core/loops.hpp"
#include "core/observer.hpp"
#include "core/string_state.hpp"

namespace solwave::core {

template <class Real, class Execution = ParallelExecution>
class AdamsBashforthStepper {
 public:
  // stop: asked between blocks of particles where a step is slow (a REAL
  // that is not the processor's); a step it cuts short is left half done,
  // for the driver to throw away (simulate.cpp).
  explicit AdamsBashforthStepper(Real timestep, Execution execution = Execution(),
                                 const StopRequest* stop = nullptr)
      : timestep_(timestep),
        half_timestep_(timestep / Real(2.0)),  // DT2=DT/2.0
        execution_(std::move(execution)),
        stop_(std::is_floating_point_v<Real> ? nullptr : stop) {}

  template <class Model>
  void do_step(Model& model, StringState<Real>& state) {
    if constexpr (requires { model.dynamics(); })
      fused_step<Model::vectorisable>(model.dynamics(), state);
    else plain_step(model, state);
    ++state.timestep;
  }

  // The number of threads the last step used.
  int threads_used() const { return execution_.threads_used(); }

 private:
  // The arrays of a step, and which formula of (2.2) it takes.
  struct Arrays {
    const Real* y;    // y_{i,k}
    Real* y_next;     // y_{i,k+1}; may be y
    Real* v;          // v_{i,k}, becomes v_{i,k+1}
    Real* a_before;   // a_{i,k-1}, becomes a_{i,k}
    bool first_step;  // ISTEP=1
  };

  // Eqs. (2.2)-(2.3) for particles lo .. hi-1, given a_{i,k} =
  // acceleration(i): v_{i,k+1} into v, y_{i,k+1} into y_next and a_{i,k}
  // into a_before, for the next step. first_step: the first formula of
  // (2.2), statement 155; else 165. Then 175.
  template <bool first_step, bool vectorise, class Acceleration>
  static void update_particles(const Arrays& arrays, std::size_t lo, std::size_t hi, Real dt,
                               Real dt2, Acceleration acceleration) {
    const Real* y = arrays.y;
    Real* y_next = arrays.y_next;
    Real* v = arrays.v;
    Real* a_before = arrays.a_before;
    for_each_particle<vectorise>(lo, hi, [=](std::size_t i) {
      const Real a = acceleration(i);
      const Real v_next = [&] {
        if constexpr (first_step) return v[i] + dt * a;
        else return v[i] + dt * (Real(1.5) * a - Real(0.5) * a_before[i]);
      }();
      y_next[i] = y[i] + dt2 * (v_next + v[i]);
      v[i] = v_next;
      a_before[i] = a;
    });
  }

  // update_particles with the step's formula: one branch, outside the loop.
  template <bool vectorise, class Acceleration>
  static void update(const Arrays& arrays, std::size_t lo, std::size_t hi, Real dt, Real dt2,
                     Acceleration acceleration) {
    if (arrays.first_step) update_particles<true, vectorise>(arrays, lo, hi, dt, dt2, acceleration);
    else update_particles<false, vectorise>(arrays, lo, hi, dt, dt2, acceleration);
  }

  static constexpr std::size_t kBlock = 512;
  // Each part's pull buffer: kBlock + 1 pulls, padded to whole cache lines.
  static constexpr std::size_t kBufferStride = kBlock + 64 / sizeof(Real);

  template <bool vectorise, class Dynamics>
  void fused_step(const Dynamics& dynamics, StringState<Real>& state) {
    const std::size_t n = state.particles();
    next_position_.resize(n);
    if (n > 0) {  // the fixed ends keep their places
      next_position_[0] = state.position[0];
      next_position_[n - 1] = state.position[n - 1];
    }
    const Arrays arrays{state.position.data(), next_position_.data(), state.velocity.data(),
                        state.previous_acceleration.data(), state.timestep == 0};
    const std::size_t first = 1, last = n > 1 ? n - 1 : 1;  // P_1 .. P_{N-2}
    const std::size_t buffers = execution_.parts(last - first);
    if (pull_buffer_.size() < buffers * kBufferStride) pull_buffer_.resize(buffers * kBufferStride);
    Real* const pull_buffers = pull_buffer_.data();
    const Real dt = timestep_, dt2 = half_timestep_;
    const StopRequest* stop = stop_;
    execution_.template run<vectorise>(
        first, last, [&](std::size_t part, std::size_t lo, std::size_t hi) {
          // The request is asked on the calling thread, which runs part 0.
          step_particles<vectorise>(dynamics, arrays, pull_buffers + part * kBufferStride, lo, hi,
                                    dt, dt2, part == 0 ? stop : nullptr);
        });
    std::swap(state.position, next_position_);
  }

  // Steps particles lo .. hi-1 (1 <= lo, hi <= N-1), block by block, with
  // pulls (kBlock + 1 of them) as the block's buffer. That buffer is on the
  // heap, not the stack, on purpose: then the compiler cannot prove that the
  // loops' stores miss it, and does not carry y[s+1] (or pull[i+1]) over to
  // the next iteration as y[s] (pull[i]), a loop-carried value that would
  // keep GCC -O3 from vectorising the loops. With stop, returns early,
  // the step half done, once it is requested.
  template <bool vectorise, class Dynamics>
  static void step_particles(const Dynamics& model, const Arrays& arrays, Real* pulls,
                             std::size_t lo, std::size_t hi, Real dt, Real dt2,
                             const StopRequest* stop) {
    const Dynamics dynamics = model;  // by value: its constants stay in registers
    const Real* y = arrays.y;
    const Real* v = arrays.v;
    for (std::size_t begin = lo; begin < hi; begin += kBlock) {
      if (stop && stop->requested()) return;
      const std::size_t end = std::min(begin + kBlock, hi);
      // The pulls of segments begin-1 .. end-1, the block's particles' two
      // sides: statements 50, 100 or 120, and the terms of 140.
      Real* pull = pulls;
      const Real* y_block = y + (begin - 1);
      for_each_particle<vectorise>(0, end - begin + 1, [=](std::size_t s) {
        pull[s] = dynamics.segment_pull(y_block[s], y_block[s + 1]);
      });
      // pull[i - begin] is segment i-1,i and pull[i - begin + 1] segment i,i+1.
      const Real* pull_at = pulls - begin;
      update<vectorise>(arrays, begin, end, dt, dt2, [=](std::size_t i) {
        return dynamics.acceleration(pull_at[i], pull_at[i + 1], v[i]);
      });
    }
  }

  // All the accelerations, from the model, then the update in place.
  template <class Model>
  void plain_step(Model& model, StringState<Real>& state) {
    const std::size_t n = state.particles();
    if (acceleration_.size() != n) acceleration_.assign(n, Real(0));
    model.accelerations(state.position, state.velocity, acceleration_);
    const Real* a = acceleration_.data();
    const Arrays arrays{state.position.data(), state.position.data(), state.velocity.data(),
                        state.previous_acceleration.data(), state.timestep == 0};
    const std::size_t first = 1, last = n > 1 ? n - 1 : 1;  // P_1 .. P_{N-2}
    const Real dt = timestep_, dt2 = half_timestep_;
    execution_.template run<Model::vectorisable>(
        first, last, [&](std::size_t /*part*/, std::size_t lo, std::size_t hi) {
          update<Model::vectorisable>(arrays, lo, hi, dt, dt2, [=](std::size_t i) { return a[i]; });
        });
  }

  Real timestep_;
  Real half_timestep_;
  Execution execution_;
  const StopRequest* stop_;          // only for a REAL that is not the processor's
  std::vector<Real> acceleration_;   // plain_step: a_{i,k}; its ends stay zero
  std::vector<Real> next_position_;  // fused_step: y_{i,k+1}
  std::vector<Real> pull_buffer_;    // fused_step: each part's block of pulls
};

}  // namespace solwave::core
