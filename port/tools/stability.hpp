// The stability estimate of `solwave check` (docs/commands/check.md): how
// fast the scheme grows a run's shortest wave, from the deck's values.
#pragma once

#include <optional>

namespace solwave::tools {

// The stability of a run, estimated from its cards (docs/commands/check.md).
// The scheme (2.2)-(2.3) applied to an oscillation y'' = -omega^2 y, with
// h = omega*DT, multiplies it each step by the roots z of
//     4z^3 + (3h^2 - 8)z^2 + (4 + 2h^2)z - h^2 = 0,
// the largest of which is above 1 for every h > 0 (about 1 + h^4/8 for small
// h): every run grows its shortest wave, the string's fastest oscillation,
// slowly at a small DT and within a few steps at h >= 1.
double step_growth(double h);

struct StabilityEstimate {
  double wave_speed = 0;  // c = sqrt(T0*DX/MASS), of the straight string
  double slope = 0;       // the largest |dy/dx| estimated from the velocities
  double speed = 0;       // the wave speed at that slope, c(slope)
  double courant = 0;     // speed*DT/DX
  double growth = 1;      // step_growth(2*courant) per step
  double steps = 0;       // how many steps it takes to grow by 10^4
};

// From the deck's MASS, DX, T0, ITEN, EPS, DT and the largest initial
// velocity: nullopt where the values make no wave (MASS, DX, T0 or DT not
// positive and finite), which check reports as non-physical instead.
std::optional<StabilityEstimate> estimate_stability(double mass, double dx, double t0, int iten,
                                                    double eps, double dt, double largest_velocity);

}  // namespace solwave::tools
