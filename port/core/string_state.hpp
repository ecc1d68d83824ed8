// The state of a discrete string (section 2 of the report) at timestep t_k:
// for each particle P_0 .. P_{N-1} its y coordinate and velocity, and the
// acceleration it had at the step before, which eq. (2.2) needs. The ends
// P_0 and P_{N-1} are fixed: their entries stay zero.
//
// Plain data, templated on the REAL type: float reproduces the 1972
// program, double is the double precision option.
#pragma once

#include <cstddef>
#include <vector>

namespace solwave::core {

template <class Real>
struct StringState {
  explicit StringState(std::size_t particles = 0)
      : position(particles, Real(0)),
        velocity(particles, Real(0)),
        previous_acceleration(particles, Real(0)) {}

  std::size_t particles() const { return position.size(); }

  std::vector<Real> position;               // y_{i,k}
  std::vector<Real> velocity;               // v_{i,k}
  std::vector<Real> previous_acceleration;  // a_{i,k-1}; unused while k = 0
  long timestep = 0;                        // k
};

}  // namespace solwave::core
