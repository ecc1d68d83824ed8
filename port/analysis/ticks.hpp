// The ticks of an axis, shared by the SVG figures and the animation so that
// both tick a range alike.
#pragma once

#include <cmath>
#include <limits>

namespace solwave::analysis {

// 1, 2, 2.5 or 5 times a power of ten: the smallest that gives at most
// `most` intervals over span.
inline double tick_step(double span, int most) {
  if (!(span > 0)) return 0.1;
  // A span beyond a double (-1e308 to 1e308): the step of its half, twice.
  if (!std::isfinite(span)) return 2 * tick_step(std::numeric_limits<double>::max() / 2, most);
  const double unit = std::pow(10.0, std::floor(std::log10(span / most)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (span / (m * unit) <= most + 1e-9) return m * unit;
  return 10 * unit;
}

// low to high widened to whole steps of its tick spacing (at most `most`
// intervals); never empty.
struct TickedRange {
  double low = 0, high = 0, step = 0;
};
inline TickedRange ticked_range(double low, double high, int most) {
  TickedRange range;
  range.step = tick_step(std::isfinite(high - low) ? high - low : high / 2 - low / 2, most);
  range.low = std::floor(low / range.step) * range.step;
  range.high = std::ceil(high / range.step) * range.step;
  if (range.high <= range.low) range.high = range.low + range.step;
  return range;
}

// The whole multiples k of step from low to high, k from first to last; none
// (first > last) unless step is a positive finite number and there are at
// most `most` of them, each a distinct double: the drawing never loops on
// its data, whatever range it has (zero, subnormal, huge, NaN).
struct TickIndices {
  long first = 0, last = -1;
};
inline TickIndices tick_indices(double low, double high, double step, int most = 100) {
  if (!(step > 0) || !std::isfinite(step) || !std::isfinite(low) || !std::isfinite(high)) return {};
  const double first = std::ceil(low / step - 1e-6), last = std::floor(high / step + 1e-6);
  if (!std::isfinite(first) || !std::isfinite(last) || std::fabs(first) > 1e15 ||
      std::fabs(last) > 1e15 || last - first > most)
    return {};
  return {static_cast<long>(first), static_cast<long>(last)};
}

}  // namespace solwave::analysis
