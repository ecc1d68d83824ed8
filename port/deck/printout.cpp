#include "deck/printout.hpp"

#include "arith/decimal_conversion.hpp"
#include "arith/historical_float.hpp"
#include "fortran_io/fixed_record.hpp"
#include "program/facts.hpp"

namespace solwave::core {

namespace {

template <class Real>
void put_real(fio::PrintStatement& statement, Real value, int d) {
  statement.put(printed_item(value, d));
}

}  // namespace

template <class Real>
PrintoutWriter<Real>::PrintoutWriter(fio::Printer& printer)
    : printer_(printer),
      page_(program::kFormat2000),
      parameters_(program::kFormat2001),
      timestep_(program::kFormat2002),
      positions_(program::kFormat2003),
      velocities_(program::kFormat2004) {}

template <class Real>
void PrintoutWriter<Real>::page_eject() {
  fio::PrintStatement(printer_, page_).end();
}

template <class Real>
void PrintoutWriter<Real>::begin_run(const RunSetup<Real>& run) {
  // PRINT 2001,N,ITEN,MASS,T0,ALPHA,G,EPS,DT,DX
  const auto& s = run.string;
  fio::PrintStatement header(printer_, parameters_);
  header.put(run.particles);
  header.put(run.tension_formula);
  // F5.3, F4.1, F6.3, F4.1, F4.2, F7.5, F5.3
  put_real(header, s.mass, 3);
  put_real(header, s.reference_tension, 1);
  put_real(header, s.viscosity, 3);
  put_real(header, s.gravity, 1);
  put_real(header, run.eps, 2);
  put_real(header, run.timestep, 5);
  put_real(header, s.segment, 3);
  header.end();
  // PRINT 2004,(V(I,2),I=2,JV) and PRINT 2004,(V(I,2),I=JV2,100)
  for (const auto& line : run.listed_velocities) {
    fio::PrintStatement velocities(printer_, velocities_);
    for (Real v : line) put_real(velocities, v, 0);  // F5.0
    velocities.end();
  }
}

template <class Real>
void PrintoutWriter<Real>::observe(const RunSetup<Real>& /*run*/, const StringState<Real>& state) {
  fio::PrintStatement timestep(printer_, timestep_);  // PRINT 2002,K
  timestep.put(static_cast<int>(state.timestep));
  timestep.end();
  // PRINT 2003,(Y(I),I=1,N): FORMAT 2003 is 10F10.5, whose records
  // fio::print_10f10_5 builds directly; a historical machine's REAL is
  // rounded by its own conversion first, item by item.
  if constexpr (arith::is_historical_v<Real>) {
    fio::PrintStatement positions(printer_, positions_);
    for (Real y : state.position) put_real(positions, y, kPositionField.digits);
    positions.end();
  } else {
    fio::print_10f10_5(printer_, state.position);
  }
}

template class PrintoutWriter<float>;
template class PrintoutWriter<double>;
template class PrintoutWriter<arith::HistoricalFloat>;

}  // namespace solwave::core
