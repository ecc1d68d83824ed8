// The dynamical difference equation (2.1) of a discrete string: the
// acceleration of each free particle P_1 .. P_{N-2} from the positions and
// velocities of the string, for any tension formula (tension.hpp).
//
//   m a_i = |T_{i,i+1}| (y_{i+1} - y_i)/r_{i,i+1}
//         - |T_{i-1,i}| (y_i - y_{i-1})/r_{i-1,i}  - alpha v_i - m g
//
// Each segment's pull |T| dy/r is computed once and used for both of its
// particles; that is the same floating-point operation on the same operands
// as the program's statement 140, which computes it twice.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "core/loops.hpp"

namespace solwave::core {

// The constants of the string that the tension formula does not use.
template <class Real>
struct StringParameters {
  Real mass = 0;               // m, of every particle
  Real gravity = 0;            // g
  Real viscosity = 0;          // alpha, the damping coefficient
  Real segment = 0;            // dx, the x distance of neighbouring particles
  Real reference_tension = 0;  // T0
};

template <class Real, class Tension>
class StringModel {
 public:
  StringModel(const StringParameters<Real>& string, Tension tension)
      : string_(string),
        tension_(tension),
        segment_squared_(string.segment * string.segment),  // DXSQ=DX**2
        weight_(string.mass * string.gravity) {}             // MASS*G

  // Vectorising is safe when the tension formula can make only one NaN
  // (loops.hpp).
  static constexpr bool vectorisable = Tension::one_nan;

  // Fills acceleration[1 .. N-2] with a_{i,k}; leaves the ends alone.
  void accelerations(const std::vector<Real>& position,
                     const std::vector<Real>& velocity,
                     std::vector<Real>& acceleration) {
    const std::size_t n = position.size(), segments = n > 0 ? n - 1 : 0;
    pull_.resize(segments);
    const Real* y = position.data();
    const Real* v = velocity.data();
    Real* pull = pull_.data();
    Real* a = acceleration.data();
    const Tension tension = tension_;
    const Real segment_squared = segment_squared_, viscosity = string_.viscosity,
               weight = weight_, mass = string_.mass;
    for_each_particle<vectorisable>(0, segments, [=](std::size_t s) {
      const Real dy = y[s + 1] - y[s];
      // R(I)=SQRT(DXSQ+(Y(IP1)-Y(I))**2), eq. (2.5)
      const Real length = std::sqrt(segment_squared + dy * dy);
      // T(I)*(Y(IP1)-Y(I))/R(I)
      pull[s] = (tension(dy, length) * dy) / length;
    });
    for_each_particle<vectorisable>(1, segments, [=](std::size_t i) {
      // A(I,2)=T(I)*..../R(I)-T(IM1)*..../R(IM1)-ALPHA*V(I,2)-MASS*G
      // A(I,2)=A(I,2)/MASS
      a[i] = (((pull[i] - pull[i - 1]) - viscosity * v[i]) - weight) / mass;
    });
  }

  const StringParameters<Real>& string() const { return string_; }
  const Tension& tension() const { return tension_; }

 private:
  StringParameters<Real> string_;
  Tension tension_;
  Real segment_squared_;
  Real weight_;
  std::vector<Real> pull_;  // per segment i,i+1: |T| dy/r
};

}  // namespace solwave::core
