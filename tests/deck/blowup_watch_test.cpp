// The blow-up watch on the run's state: the first position of a run that
// F10.5 does not print as a number (NaN, Infinity, asterisks) is told once,
// with its field as the printout holds it, in either dialect and REAL; in
// a CSV table only a value that is not finite counts.
#include "deck/blowup_watch.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "fortran_io/edit_output.hpp"

namespace solwave::core {
namespace {

template <class Real>
RunSetup<Real> run_of(int number, int particles) {
  RunSetup<Real> run;
  run.number = number;
  run.particles = particles;
  run.string = {Real(0.01), Real(0), Real(0), Real(0.02), Real(10)};
  return run;
}

template <class Real>
StringState<Real> state_of(long step, std::vector<Real> y) {
  StringState<Real> state(y.size());
  state.position = std::move(y);
  state.timestep = step;
  return state;
}

std::string told(const std::string& timestep, const std::string& field, int particle, int run = 1) {
  return "test.deck: warning: run " + std::to_string(run) + " blows up: timestep " + timestep +
         " prints \"" + field + "\" for particle P" + std::to_string(particle) + " (Y(" +
         std::to_string(particle + 1) + ")); the printout goes on as the program's\n";
}

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

TEST(BlowupWatch, TellsTheFirstFieldThatIsNoNumberOncePerRun) {
  std::ostringstream out;
  BlowupWatch<float> watch("test.deck", fio::Dialect::gfortran, false, out);
  const RunSetup<float> one = run_of<float>(1, 5), two = run_of<float>(2, 4);
  watch.observe(one, state_of<float>(0, {0, 0, 0, 0, 0}));
  // Values past the quick test's bound (999) that still print as numbers.
  watch.observe(one, state_of<float>(1, {0, 9999.99f, -999.99f, 5000, 0}));
  EXPECT_EQ(out.str(), "");
  watch.observe(one, state_of<float>(2, {0, 1.5f, kNaN, -kInf, 0}));
  EXPECT_EQ(out.str(), told("2", "NaN", 2));
  watch.observe(one, state_of<float>(3, {0, kNaN, kNaN, kNaN, 0}));
  EXPECT_EQ(out.str(), told("2", "NaN", 2));  // once a run
  out.str("");
  // Asterisks: five digits before the point, or four and a '-'.
  watch.observe(two, state_of<float>(40, {0, 1.0f, -1000.0f, 0}));
  EXPECT_EQ(out.str(), told("40", "**********", 2, 2));
  out.str("");
  BlowupWatch<float> positive("test.deck", fio::Dialect::gfortran, false, out);
  positive.observe(one, state_of<float>(7, {0, 10000.0f, 0}));
  EXPECT_EQ(out.str(), told("7", "**********", 1));
}

TEST(BlowupWatch, SaysTheFieldAsTheDialectPrintsIt) {
  std::ostringstream out;
  BlowupWatch<float> f2c("test.deck", fio::Dialect::f2c, false, out);
  f2c.observe(run_of<float>(1, 3), state_of<float>(9, {0, -kNaN, 0}));
  f2c.observe(run_of<float>(2, 3), state_of<float>(9, {0, -kInf, 0}));
  EXPECT_EQ(out.str(), told("9", "-nan", 1) + told("9", "-inf", 1, 2));
  out.str("");
  BlowupWatch<float> gfortran("test.deck", fio::Dialect::gfortran, false, out);
  gfortran.observe(run_of<float>(1, 3), state_of<float>(9, {0, -kInf, 0}));
  EXPECT_EQ(out.str(), told("9", "-Infinity", 1));
  // The text is the printout's field, without its blanks.
  std::string field;
  fio::edit_f(field, -kInf, 10, 5, fio::Dialect::gfortran);
  EXPECT_EQ(field, " -Infinity");
}

TEST(BlowupWatch, DoublePrecisionAsItPrints) {
  std::ostringstream out;
  BlowupWatch<double> watch("test.deck", fio::Dialect::gfortran, false, out);
  watch.observe(run_of<double>(1, 4), state_of<double>(3, {0, 9999.999994, -999.999994, 0}));
  EXPECT_EQ(out.str(), "");
  watch.observe(run_of<double>(1, 4), state_of<double>(4, {0, 9999.999996, 0, 0}));
  EXPECT_EQ(out.str(), told("4", "**********", 1));
}

TEST(BlowupWatch, ACsvTableCountsOnlyWhatIsNotFinite) {
  std::ostringstream out;
  BlowupWatch<float> watch("test.deck", fio::Dialect::gfortran, true, out);
  StringState<float> state = state_of<float>(5, {0, 1e30f, -20000.0f, 0});
  watch.observe(run_of<float>(1, 4), state);
  EXPECT_EQ(out.str(), "");
  state.velocity[2] = -kNaN;
  watch.observe(run_of<float>(1, 4), state);
  EXPECT_EQ(out.str(), told("5", "-nan", 2));
}

}  // namespace
}  // namespace solwave::core
