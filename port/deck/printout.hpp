// The 1972 program's printout as an observer: its FORMAT statements, with
// the text exactly as in legacy/solwave.f, edited by the FORTRAN runtime
// (fortran_io). A run's header is PRINT 2001 and two PRINT 2004; every
// observed timestep is PRINT 2002 and PRINT 2003; a new string (N card)
// starts a page with PRINT 2000.
#pragma once

#include "arith/decimal_conversion.hpp"
#include "arith/historical_float.hpp"
#include "core/observer.hpp"
#include "fortran_io/format.hpp"
#include "fortran_io/printer.hpp"

namespace solwave::core {

// FORMAT 2003, (10F10.5): F10.5 for each Y(I) of the table.
struct FieldEdit {
  int width, digits;
};
inline constexpr FieldEdit kPositionField{10, 5};

// The item an Fw.d field of the printout edits for a value of the run's
// REAL: the value; a historical machine's value rounded to the d decimals
// by its F output conversion first (arith/decimal_conversion.hpp), which
// Fw.d then prints digit for digit.
template <class Real>
auto printed_item(Real value, int d) {
  if constexpr (arith::is_historical_v<Real>)
    return arith::round_for_output(value.value(), d, arith::current_model().output);
  else return value;
}

template <class Real>
class PrintoutWriter : public Observer<Real> {
 public:
  explicit PrintoutWriter(fio::Printer& printer);

  void page_eject();  // PRINT 2000
  void begin_run(const RunSetup<Real>& run) override;
  void observe(const RunSetup<Real>& run, const StringState<Real>& state) override;

 private:
  fio::Printer& printer_;
  fio::Format page_;        // 2000
  fio::Format parameters_;  // 2001
  fio::Format timestep_;    // 2002
  fio::Format positions_;   // 2003
  fio::Format velocities_;  // 2004
};

extern template class PrintoutWriter<float>;
extern template class PrintoutWriter<double>;

}  // namespace solwave::core
