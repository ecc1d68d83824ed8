#include "core/printout.hpp"

namespace solwave::core {

template <class Real>
Printout<Real>::Printout(fio::Printer& printer)
    : printer_(printer),
      page_("(1H1)"),
      parameters_("(5X,'N= ',I3,5X,'TENSION FORMULA= ',I1,/,5X,'MASS= ',F5.3,"
                  "5X,'T0= ',F4.1,5X,'ALPHA= ',F6.3,/,5X,'G= ',F4.1,5X,'EPS= ',F4.2,/"
                  ",5X,'DT= ',F7.5,5X,'DX= ',F5.3)"),
      timestep_("(' TIMESTEP= ',I5)"),
      positions_("(10F10.5)"),
      velocities_("(' VELOCITIES= ',6F5.0)") {}

template <class Real>
void Printout<Real>::page_eject() {
  fio::PrintStatement(printer_, page_).end();
}

template <class Real>
void Printout<Real>::begin_run(const Run<Real>& run) {
  // PRINT 2001,N,ITEN,MASS,T0,ALPHA,G,EPS,DT,DX
  const auto& s = run.string;
  fio::PrintStatement header(printer_, parameters_);
  header.put(run.particles);
  header.put(run.tension_formula);
  for (Real value : {s.mass, s.reference_tension, s.viscosity, s.gravity, run.eps,
                     run.timestep, s.segment})
    header.put(value);
  header.end();
  // PRINT 2004,(V(I,2),I=2,JV) and PRINT 2004,(V(I,2),I=JV2,100)
  for (const auto& line : run.listed_velocities) {
    fio::PrintStatement velocities(printer_, velocities_);
    for (Real v : line) velocities.put(v);
    velocities.end();
  }
}

template <class Real>
void Printout<Real>::observe(const Run<Real>& /*run*/, const StringState<Real>& state) {
  fio::PrintStatement timestep(printer_, timestep_);  // PRINT 2002,K
  timestep.put(static_cast<int>(state.timestep));
  timestep.end();
  fio::PrintStatement positions(printer_, positions_);  // PRINT 2003,(Y(I),I=1,N)
  for (Real y : state.position) positions.put(y);
  positions.end();
}

template class Printout<float>;
template class Printout<double>;

}  // namespace solwave::core
