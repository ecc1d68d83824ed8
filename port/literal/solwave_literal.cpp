// Line-for-line translation of legacy/solwave.f (S. T. Jones, appendix to
// D. Greenspan, "Discrete Solitary Waves", UW-Madison CS TR #167, 1972).
//
// Every executable statement is one C++ statement or a small fixed block, in
// the FORTRAN's order, under its FORTRAN label. The GO TO structure, the
// FORMAT texts, the names, single precision and the order of evaluation are
// the program's. FORTRAN parses A-B-C as (A-B)-C and A*B/C as (A*B)/C, and
// C++ does the same, so each expression below is written as in the listing;
// X**2 is X*X, as gfortran and f2c compute it; a REAL constant such as 2.0 is
// REAL(2.0), FLOAT(I-1) is REAL(I - 1), and SQRT and ABS are the type's.
//
// Departures (listed in legacy/RECONSTRUCTION.md): where the program would
// take a subscript outside DIMENSION 510 or divide by zero in MOD, a guard
// stops the run with a DeckError that names the card field responsible.
// Beside the program, not in it: the caller's observers are shown each run
// and each printed state, and its stop request (a termination signal) is
// asked after each step (RunHooks, solwave_literal.hpp).

#include "literal/solwave_literal.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "fortran_io/field_error.hpp"
#include "fortran_io/format.hpp"
#include "literal/fortran_array.hpp"
#include "literal/machine_statements.hpp"

namespace solwave::literal {
namespace {

using fio::Format;

// The FORMAT statements, as written in the listing.
const Format F1001{"(16I5)"};
const Format F1002{"(2F10.5,3I5)"};
const Format F1003{"(8F10.5)"};
const Format F1004{"(16F5.0)"};
const Format F2000{"(1H1)"};
const Format F2001{
    "(5X,'N= ',I3,5X,'TENSION FORMULA= ',I1,/,5X,'MASS= ',F5.3,"
    "5X,'T0= ',F4.1,5X,'ALPHA= ',F6.3,/,5X,'G= ',F4.1,5X,'EPS= ',F4.2,/"
    ",5X,'DT= ',F7.5,5X,'DX= ',F5.3)"};
const Format F2002{"(' TIMESTEP= ',I5)"};
const Format F2003{"(10F10.5)"};
const Format F2004{"(' VELOCITIES= ',6F5.0)"};

constexpr int DIMENSION = 510;

std::string element(const char* array, int i, int j) {
  return fmt::format("{}({},{})", array, i, j);
}

template <class REAL>
void run_program(fio::CardReader& cards, fio::Printer& printer, const RunHooks<REAL>& hooks) {
  using std::abs;
  using std::sqrt;
  using ReadStatement = typename Statements<REAL>::Read;
  using PrintStatement = typename Statements<REAL>::Print;
  // REAL MASS; the other names are typed by their first letter.
  REAL MASS = 0, G = 0, ALPHA = 0, DX = 0, T0 = 0, DXSQ = 0, DT = 0, EPS = 0, DT2 = 0;
  REAL OME = 0, RDX = 0, DYDX = 0;
  int N = 0, ITEN = 0, IEND = 0, NM1 = 0, ITEPS = 0, KMAX = 0, IPRINT = 0;
  int I = 0, IV = 0, JV = 0, JV2 = 0, K = 0, ISTEP = 0, IP1 = 0, IM1 = 0;
  // DIMENSION X(510),Y(510),V(510,2),A(510,2),R(510),T(510)
  Array1<REAL, DIMENSION> X("X(510)"), Y("Y(510)"), R("R(510)"), T("T(510)");
  Array2<REAL, DIMENSION, 2> V("V(510,2)"), A("A(510,2)");
  // Where N, JV, JV2 and IPRINT were punched, for the guards' messages.
  fio::FieldLocation N_field, JV_field, JV2_field, IPRINT_field;
  // Not the program's: the run and its printed states as the observers
  // are shown them.
  core::RunSetup<REAL> observed_run;
  observed_run.number = 0;  // counted up as each run begins
  core::StringState<REAL> observed;
  auto begin_observed_run = [&] {
    if (hooks.observers.empty()) return;
    ++observed_run.number;
    observed_run.particles = N;
    observed_run.string = {MASS, G, ALPHA, DX, T0};
    observed_run.tension_formula = ITEN;
    observed_run.eps = EPS;
    observed_run.timestep = DT;
    observed_run.timesteps = KMAX;
    observed_run.print_interval = IPRINT;
    observed_run.initial_velocity.clear();
    for (int i = 1; i <= N; ++i) observed_run.initial_velocity.push_back(V(i, 2));
    for (core::Observer<REAL>* observer : hooks.observers) observer->begin_run(observed_run);
  };
  auto observe = [&] {
    if (hooks.observers.empty()) return;
    const auto n = static_cast<std::size_t>(N > 0 ? N : 0);
    observed.position.resize(n);
    observed.velocity.resize(n);
    observed.previous_acceleration.resize(n);
    for (int i = 1; i <= N; ++i) {
      observed.position[static_cast<std::size_t>(i - 1)] = Y(i);
      observed.velocity[static_cast<std::size_t>(i - 1)] = V(i, 2);
      observed.previous_acceleration[static_cast<std::size_t>(i - 1)] = A(i, 2);
    }
    observed.timestep = K;
    for (core::Observer<REAL>* observer : hooks.observers) observer->observe(observed_run, observed);
  };

  // C     SPECIFY INPUT PARAMETERS
  {  // READ 1003,MASS,G,ALPHA,DX,T0
    ReadStatement rd(cards, F1003, "1003");
    rd.get(MASS, "MASS");
    rd.get(G, "G");
    rd.get(ALPHA, "ALPHA");
    rd.get(DX, "DX");
    rd.get(T0, "T0");
    rd.end();
  }
L5: {  // READ 1001,N,ITEN,IEND
    ReadStatement rd(cards, F1001, "1001");
    rd.get(N, "N");
    N_field = rd.last_field();
    rd.get(ITEN, "ITEN");
    rd.get(IEND, "IEND");
    rd.end();
  }
  {  // PRINT 2000
    PrintStatement p(printer, F2000);
    p.end();
  }
  NM1 = N - 1;
  DXSQ = DX * DX;
L9: {  // READ 1002,DT,EPS,ITEPS,KMAX,IPRINT
    ReadStatement rd(cards, F1002, "1002");
    rd.get(DT, "DT");
    rd.get(EPS, "EPS");
    rd.get(ITEPS, "ITEPS");
    rd.get(KMAX, "KMAX");
    rd.get(IPRINT, "IPRINT");
    IPRINT_field = rd.last_field();
    rd.end();
  }
  DT2 = DT / REAL(2.0);
  // C     SPECIFY INITIAL POSITIONS, VELOCITIES, ACCELERATIONS
L15:
  if (N > DIMENSION)  // guard: DO 10 would store X(511)
    throw fio::field_error(cards, N_field,
                           fmt::format("N = {} is more than the program's DIMENSION {} "
                                       "(the core engine has no such limit)",
                                       N, DIMENSION));
  for (I = 1; I <= N; ++I) {  // DO 10 I=1,N
    X(I) = REAL(I - 1) * DX;
    Y(I) = REAL(0.0);
    V(I, 2) = REAL(0.0);
    A(I, 2) = REAL(0.0);
  }  // 10 CONTINUE
  {  // READ 1001,IV,JV,JV2
    ReadStatement rd(cards, F1001, "1001");
    rd.get(IV, "IV");
    rd.get(JV, "JV");
    JV_field = rd.last_field();
    rd.get(JV2, "JV2");
    JV2_field = rd.last_field();
    rd.end();
  }
  if (JV > DIMENSION)  // guard: the READ would store V(511,2)
    throw fio::field_error(cards, JV_field,
                           fmt::format("JV = {} is more than the DIMENSION {} of V", JV,
                                       DIMENSION));
  {  // READ 1004,(V(I,2),I=2,JV)
    ReadStatement rd(cards, F1004, "1004");
    for (I = 2; I <= JV; ++I) rd.get(V(I, 2), element("V", I, 2));
    rd.end();
  }
  if (JV2 < 1)  // guard: the READ would store V(0,2)
    throw fio::field_error(cards, JV2_field,
                           fmt::format("JV2 = {} is below the first subscript 1 of V", JV2));
  {  // READ 1004,(V(I,2),I=JV2,100)
    ReadStatement rd(cards, F1004, "1004");
    for (I = JV2; I <= 100; ++I) rd.get(V(I, 2), element("V", I, 2));
    rd.end();
  }
  K = 0;
  ISTEP = 1;
  begin_observed_run();
  // C     PRINT INITIAL CONDITIONS & PARAMETERS
  {  // PRINT 2001,N,ITEN,MASS,T0,ALPHA,G,EPS,DT,DX
    PrintStatement p(printer, F2001);
    p.put(N);
    p.put(ITEN);
    p.put(MASS);
    p.put(T0);
    p.put(ALPHA);
    p.put(G);
    p.put(EPS);
    p.put(DT);
    p.put(DX);
    p.end();
  }
  {  // PRINT 2004,(V(I,2),I=2,JV)
    PrintStatement p(printer, F2004);
    for (I = 2; I <= JV; ++I) p.put(V(I, 2));
    p.end();
  }
  {  // PRINT 2004,(V(I,2),I=JV2,100)
    PrintStatement p(printer, F2004);
    for (I = JV2; I <= 100; ++I) p.put(V(I, 2));
    p.end();
  }
  {  // PRINT 2002,K
    PrintStatement p(printer, F2002);
    p.put(K);
    p.end();
  }
  {  // PRINT 2003,(Y(I),I=1,N)
    PrintStatement p(printer, F2003);
    for (I = 1; I <= N; ++I) p.put(Y(I));
    p.end();
  }
  observe();
  // C     UPDATE VELOCITIES, ACCELERATIONS
L39:
  K = K + 1;
  for (I = 1; I <= N; ++I) {  // DO 40 I=1,N
    V(I, 1) = V(I, 2);
    A(I, 1) = A(I, 2);
  }  // 40 CONTINUE
  // C     COMPUTE TENSION BETWEEN NEIGHBORING PARTICLES
  for (I = 1; I <= NM1; ++I) {  // DO 50 I=1,NM1
    IP1 = I + 1;
    R(I) = sqrt(DXSQ + (Y(IP1) - Y(I)) * (Y(IP1) - Y(I)));
  }  // 50 CONTINUE
  switch (ITEN) {  // GO TO (99,110),ITEN
    case 1: goto L99;
    case 2: goto L110;
    default: break;  // FORTRAN 77 11.2: out of range, on to the next statement
  }
L99:
  OME = REAL(1.0) - EPS;
  for (I = 1; I <= NM1; ++I) {  // DO 100 I=1,NM1
    RDX = R(I) / DX;
    T(I) = T0 * (OME * RDX + EPS * (RDX * RDX));
  }  // 100 CONTINUE
  goto L130;
L110:
  for (I = 1; I <= NM1; ++I) {  // 110 DO 120 I=1,NM1
    IP1 = I + 1;
    DYDX = abs((Y(IP1) - Y(I)) / DX);
    T(I) = T0 * (REAL(1.0) + DYDX + EPS * (DYDX * DYDX));
  }  // 120 CONTINUE
  // C     COMPUTE ACCELERATION
L130:
  for (I = 2; I <= NM1; ++I) {  // 130 DO 140 I=2,NM1
    IP1 = I + 1;
    IM1 = I - 1;
    A(I, 2) = T(I) * (Y(IP1) - Y(I)) / R(I) - T(IM1) * (Y(I) - Y(IM1)) / R(IM1) -
              ALPHA * V(I, 2) - MASS * G;
    A(I, 2) = A(I, 2) / MASS;
  }  // 140 CONTINUE
  // C     COMPUTE VELOCITIES, POSITIONS, CURRENT TIMESTEP
  switch (ISTEP) {  // GO TO (150,160),ISTEP
    case 1: goto L150;
    case 2: goto L160;
    default: break;
  }
L150:
  for (I = 2; I <= NM1; ++I) {  // DO 155 I=2,NM1
    V(I, 2) = V(I, 1) + DT * A(I, 2);
  }  // 155 CONTINUE
  ISTEP = 2;
  goto L170;
L160:
  for (I = 2; I <= NM1; ++I) {  // 160 DO 165 I=2,NM1
    V(I, 2) = V(I, 1) + DT * (REAL(1.5) * A(I, 2) - REAL(0.5) * A(I, 1));
  }  // 165 CONTINUE
L170:
  for (I = 2; I <= NM1; ++I) {  // 170 DO 175 I=2,NM1
    Y(I) = Y(I) + DT2 * (V(I, 2) + V(I, 1));
  }  // 175 CONTINUE
  if (IPRINT == 0)  // guard: MOD(K,0) is the program's SIGFPE
    throw fio::field_error(cards, IPRINT_field,
                           fmt::format("IPRINT = 0: MOD(K,IPRINT) divides by zero at "
                                       "timestep {} (the 1972 program dies here)",
                                       K));
  if (K % IPRINT != 0) goto L180;  // IF(MOD(K,IPRINT).NE.0) GO TO 180
  // C     PRINT
  {  // PRINT 2002,K
    PrintStatement p(printer, F2002);
    p.put(K);
    p.end();
  }
  {  // PRINT 2003,(Y(I),I=1,N)
    PrintStatement p(printer, F2003);
    for (I = 1; I <= N; ++I) p.put(Y(I));
    p.end();
  }
  observe();
L180:
  if (hooks.stop && hooks.stop->requested()) throw core::RunStopped();  // not the program's
  if (K < KMAX) goto L39;
  if (IV == 0) goto L15;
  if (ITEPS == 0) goto L9;
  if (IEND == 0) goto L5;
  // STOP
}

}  // namespace

void run(fio::CardReader& cards, fio::Printer& printer, const RunHooks<float>& hooks) {
  run_program<float>(cards, printer, hooks);
}

void run(fio::CardReader& cards, fio::Printer& printer, const arith::ArithmeticModel& machine,
         const RunHooks<arith::HistoricalFloat>& hooks) {
  const arith::ModelScope scope(machine);
  run_program<arith::HistoricalFloat>(cards, printer, hooks);
}

}  // namespace solwave::literal
