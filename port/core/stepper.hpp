// The time stepping of the report, eqs. (2.2)-(2.3), for the free particles
// P_1 .. P_{N-2} (P_0 and P_{N-1} are fixed):
//
//   v_{i,1}   = v_{i,0} + dt a_{i,0}                          (k = 0)
//   v_{i,k+1} = v_{i,k} + dt (3/2 a_{i,k} - 1/2 a_{i,k-1})    (k >= 1)
//   y_{i,k+1} = y_{i,k} + dt/2 (v_{i,k+1} + v_{i,k})
//
// The stepper knows nothing of the tension or of I/O: it asks the model for
// the accelerations a_{i,k} (string_model.hpp) and keeps them as the state's
// previous accelerations for the next step; the model says whether its
// loops may be vectorised (loops.hpp), and the stepper's follow.
//
// Per particle this is the program's statements 155/165 and 175 with the
// same REAL operations in the same order: V(I,1)+DT*A(I,2), or
// V(I,1)+DT*(1.5*A(I,2)-0.5*A(I,1)), then Y(I)+DT2*(V(I,2)+V(I,1)).
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "core/loops.hpp"
#include "core/string_state.hpp"

namespace solwave::core {

template <class Real>
class ExplicitStepper {
 public:
  explicit ExplicitStepper(Real timestep)
      : timestep_(timestep), half_timestep_(timestep / Real(2.0)) {}  // DT2=DT/2.0

  template <class Model>
  void do_step(Model& model, StringState<Real>& state) {
    const std::size_t n = state.particles();
    if (acceleration_.size() != n) acceleration_.assign(n, Real(0));
    model.accelerations(state.position, state.velocity, acceleration_);

    const Real dt = timestep_, dt2 = half_timestep_;
    Real* y = state.position.data();
    Real* v = state.velocity.data();
    const Real* a = acceleration_.data();
    const Real* a_before = state.previous_acceleration.data();
    const std::size_t last = n > 0 ? n - 1 : 0;
    if (state.timestep == 0) {  // ISTEP=1: the first formula of (2.2)
      for_each_particle<Model::vectorisable>(1, last, [=](std::size_t i) {
        const Real v_next = v[i] + dt * a[i];
        y[i] = y[i] + dt2 * (v_next + v[i]);
        v[i] = v_next;
      });
    } else {
      for_each_particle<Model::vectorisable>(1, last, [=](std::size_t i) {
        const Real v_next = v[i] + dt * (Real(1.5) * a[i] - Real(0.5) * a_before[i]);
        y[i] = y[i] + dt2 * (v_next + v[i]);
        v[i] = v_next;
      });
    }
    std::swap(state.previous_acceleration, acceleration_);
    ++state.timestep;
  }

 private:
  Real timestep_;
  Real half_timestep_;
  std::vector<Real> acceleration_;  // a_{i,k}; its ends stay zero
};

}  // namespace solwave::core
