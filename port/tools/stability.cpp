#include "tools/stability.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

namespace solwave::tools {

namespace {

// F'(s)/T0: the stiffness of a segment against a change of its rise, for
// the y-force F(s) = |T| dy/r of (2.1) at slope s = |dy/dx| >= 0.
double stiffness(int iten, double eps, double s) {
  const double root = std::sqrt(1 + s * s);
  if (iten == 2)  // |T| = T0*(1 + s + eps*s^2), F/T0 = (1 + s + eps*s^2) s/r
    return (1 + 2 * eps * s) * s / root + (1 + s + eps * s * s) / (root * root * root);
  // (2.4), and ITEN neither 1 nor 2 (law 1): F/T0 = (1-eps) s + eps s r
  return (1 - eps) + eps * (1 + 2 * s * s) / root;
}

}  // namespace

double step_growth(double h) {
  // Durand-Kerner on z^3 + a z^2 + b z + c.
  const std::complex<double> a = (3 * h * h - 8) / 4, b = (4 + 2 * h * h) / 4, c = -h * h / 4;
  const auto p = [&](std::complex<double> z) { return ((z + a) * z + b) * z + c; };
  std::complex<double> z[3] = {{0.4, 0.9}, {0.4, 0.9}, {0.4, 0.9}};
  z[1] = z[0] * z[0];
  z[2] = z[1] * z[0];
  for (int iteration = 0; iteration < 500; ++iteration) {
    double change = 0;
    for (int i = 0; i < 3; ++i) {
      std::complex<double> d = 1;
      for (int j = 0; j < 3; ++j)
        if (j != i) d *= z[i] - z[j];
      if (d == 0.0) continue;
      const std::complex<double> step = p(z[i]) / d;
      z[i] -= step;
      change = std::max(change, std::abs(step));
    }
    if (change < 1e-15) break;
  }
  return std::max({std::abs(z[0]), std::abs(z[1]), std::abs(z[2])});
}

std::optional<StabilityEstimate> estimate_stability(double mass, double dx, double t0, int iten,
                                                    double eps, double dt,
                                                    double largest_velocity) {
  for (double value : {mass, dx, t0, dt})
    if (!(value > 0) || !std::isfinite(value)) return std::nullopt;
  if (!std::isfinite(eps) || !std::isfinite(largest_velocity)) return std::nullopt;
  StabilityEstimate e;
  e.wave_speed = std::sqrt(t0 * dx / mass);
  // The slope: a simple wave of the continuous string m/dx y_tt = (F(y_x))_x
  // carries the velocity v = integral from 0 to s of c(u) du, with
  // c(u) = sqrt(F'(u) dx/m); the slope is where that reaches the largest
  // velocity given (for the linear law, s = v/c: d'Alembert's bound).
  const auto speed_at = [&](double s) {
    return e.wave_speed * std::sqrt(std::max(stiffness(iten, eps, s), 0.0));
  };
  const bool nonlinear = iten == 2 || eps != 0;
  e.speed = e.wave_speed;
  if (nonlinear && largest_velocity > 0) {
    const double step = largest_velocity / e.wave_speed / 2000;
    double v = 0, s = 0, previous = speed_at(0);
    for (int i = 0; i < 200000 && v < largest_velocity; ++i) {
      const double next = speed_at(s + step);
      v += (previous + next) / 2 * step;
      s += step;
      previous = next;
      e.speed = std::max(e.speed, next);  // the fastest wave at any slope up to s
    }
    e.slope = s;
  } else {
    e.slope = largest_velocity / e.wave_speed;
  }
  e.courant = e.speed * dt / dx;
  // The shortest wave, y(i) alternating, oscillates at omega = 2c/DX.
  e.growth = step_growth(2 * e.courant);
  // F10.5 prints asterisks from |y| = 10^4: the threshold is a growth of
  // the shortest wave by 10^4 over the run (docs/commands/check.md gives
  // the runs it was checked against).
  e.steps =
      e.growth > 1 ? std::log(1e4) / std::log(e.growth) : std::numeric_limits<double>::infinity();
  return e;
}

}  // namespace solwave::tools
