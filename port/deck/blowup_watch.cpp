#include "deck/blowup_watch.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstddef>
#include <string_view>
#include <type_traits>

#include "arith/historical_float.hpp"
#include "deck/printout.hpp"
#include "fortran_io/deck_error.hpp"
#include "fortran_io/edit_output.hpp"

namespace solwave::core {

namespace {

template <class Real>
double as_double(Real value) {
  if constexpr (arith::is_historical_v<Real>) return value.value();
  else return static_cast<double>(value);
}

// Whether every |y| is at most bound (NaN is not), in vector lanes: the
// quick test of a table whose values all print as numbers.
template <class Real>
bool all_within(const std::vector<Real>& y, Real bound) {
  const Real* p = y.data();
  int outside = 0;
#pragma omp simd reduction(| : outside)
  for (std::size_t i = 0; i < y.size(); ++i) outside |= !(std::fabs(p[i]) <= bound);
  return outside == 0;
}

std::string_view trimmed(std::string_view text) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  return text;
}

}  // namespace

template <class Real>
void BlowupWatch<Real>::observe(const RunSetup<Real>& run, const StringState<Real>& state) {
  if (run.number == warned_run_) return;
  const std::size_t n = state.particles();
  if (csv_) {
    // x, y and v as the row prints them; only a NaN or an infinity is not
    // a number there.
    for (std::size_t i = 0; i < n; ++i) {
      for (const Real value : {abscissa(run, i), state.position[i], state.velocity[i]}) {
        if (std::isfinite(as_double(value))) continue;
        warn(run.number, state.timestep, i, fmt::format("{}", value));
        return;
      }
    }
    return;
  }
  // FORMAT 2003's field for each position, as the printout edits it
  // (printout.hpp): every |y| up to f_number_bound prints as a number; past
  // it, the edit itself says.
  const int w = kPositionField.width, d = kPositionField.digits;
  if constexpr (std::is_floating_point_v<Real>)
    if (all_within(state.position, static_cast<Real>(fio::f_number_bound(w, d)))) return;
  for (std::size_t i = 0; i < n; ++i) {
    const auto item = printed_item(state.position[i], d);
    if (fio::f_prints_a_number(item, w, d, dialect_)) continue;
    std::string field;
    fio::edit_f(field, item, w, d, dialect_);
    warn(run.number, state.timestep, i, std::string(trimmed(field)));
    return;
  }
}

template <class Real>
void BlowupWatch<Real>::warn(int run, long step, std::size_t particle, const std::string& field) {
  warned_run_ = run;
  warnings_ << deck_name_ << ": warning: run " << run << " blows up: timestep " << step
            << " prints \"" << fio::printable(field) << "\" for particle P" << particle << " (Y("
            << particle + 1 << ")); the printout goes on as the program's\n"
            << std::flush;
}

template class BlowupWatch<float>;
template class BlowupWatch<double>;
template class BlowupWatch<arith::HistoricalFloat>;

}  // namespace solwave::core
