// The deck front end: the 1972 program's control flow over its cards,
// statements 5 to 180 and the IF chain after the run, without a GO TO:
//
//   READ 1003 constants                               once
//   5   READ 1001 N card, PRINT 2000                  loop: strings
//   9   READ 1002 DT card                             loop: timesteps
//   15  READ 1001 IV card, READ 1004 twice, run       loop: while IV = 0
//       ... IF(ITEPS.EQ.0) GO TO 9, IF(IEND.EQ.0) GO TO 5, STOP
#include "core/run_deck.hpp"

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "core/csv_table.hpp"
#include "core/deck_cards.hpp"
#include "core/energy.hpp"
#include "core/printout.hpp"
#include "core/simulate.hpp"
#include "fortran_io/deck_error.hpp"

namespace solwave::core {

namespace {

// The 1972 program's DIMENSION X(510),Y(510),V(510,2),...
constexpr int kProgramDimension = 510;

template <class Real>
class DeckRunner {
 public:
  DeckRunner(fio::CardReader& cards, fio::Printer& printer, const DeckOptions& options,
             std::ostream& warnings)
      : cards_(cards), warnings_(warnings), progress_(warnings, options.progress) {
    if (options.format == TableFormat::printout) {
      printout_ = std::make_unique<Printout<Real>>(printer);
      observers_.push_back(printout_.get());
    } else {
      csv_ = std::make_unique<CsvTable<Real>>(printer);
      observers_.push_back(csv_.get());
    }
    if (options.energy) {
      energy_ = std::make_unique<EnergyLine<Real>>(printer);
      observers_.push_back(energy_.get());
    }
  }

  void run() {
    const ConstantsCard<Real> constants = cards_.read_constants();
    for (;;) {  // 5
      const StringCard string = cards_.read_string();
      if (printout_) printout_->page_eject();
      check(string);
      for (;;) {  // 9
        const TimestepCard<Real> timestep = cards_.read_timestep();
        VelocityCard velocities;
        do {  // 15
          velocities = cards_.read_velocity_ranges();
          run_one(make_run(constants, string, timestep, velocities), timestep);
        } while (velocities.last_velocities == 0);
        if (timestep.last_timestep != 0) break;
      }
      if (string.last_string != 0) return;  // STOP
    }
  }

 private:
  void warn(const fio::FieldLocation& field, const std::string& message) {
    warnings_ << "solwave: " << cards_.cards().deck_name() << ':' << field.card << ':'
              << field.first_column << ": warning: " << message << '\n';
  }

  [[noreturn]] void fail(const fio::FieldLocation& field, const std::string& message) {
    throw fio::DeckError(cards_.cards().deck_name(), field.card, field.first_column, message);
  }

  void check(const StringCard& string) {
    if (string.particles > kProgramDimension)
      warn(string.particles_field,
           "N = " + std::to_string(string.particles) +
               " is more than the 1972 program's DIMENSION 510 could hold; running it anyway");
    if (string.tension_formula != 1 && string.tension_formula != 2)
      warn(string.tension_formula_field,
           "ITEN = " + std::to_string(string.tension_formula) +
               " is neither 1 nor 2: GO TO (99,110),ITEN falls through to tension formula 1");
  }

  // Reads the velocity cards and describes the run.
  Run<Real> make_run(const ConstantsCard<Real>& constants, const StringCard& string,
                     const TimestepCard<Real>& timestep, const VelocityCard& ranges) {
    const int jv = ranges.first_last, jv2 = ranges.second_first;
    if (jv2 < 1)
      fail(ranges.second_first_field,
           "JV2 = " + std::to_string(jv2) +
               ": READ 1004,(V(I,2),I=JV2,100) would store V(" + std::to_string(jv2) +
               ",2), outside the velocity array, whose first index is 1");
    if (jv > kProgramDimension)
      warn(ranges.first_last_field,
           "JV = " + std::to_string(jv) +
               ": READ 1004,(V(I,2),I=2,JV) overruns the 1972 program's V(510,2); running it "
               "anyway");

    Run<Real> run;
    run.number = ++runs_;
    run.particles = string.particles;
    run.string = {constants.mass, constants.gravity, constants.viscosity, constants.segment,
                  constants.reference_tension};
    run.tension_formula = string.tension_formula;
    run.eps = timestep.eps;
    run.timestep = timestep.timestep;
    run.timesteps = timestep.timesteps;
    run.print_interval = timestep.print_interval;

    // V(I,2) from I = 1, zero as statement 15 leaves V(1..N,2). Entries past
    // N keep stale values in the program, but only the ones just read are
    // printed, and none past N-1 moves a particle.
    std::vector<Real> v(static_cast<std::size_t>(std::max({string.particles, jv, 100})) + 1,
                        Real(0));
    cards_.read_velocities(v, 2, jv);
    cards_.read_velocities(v, jv2, kSecondVelocitiesLast);
    run.listed_velocities = {listed(v, 2, jv), listed(v, jv2, kSecondVelocitiesLast)};
    // Index I is particle I-1.
    run.initial_velocity.assign(v.begin() + 1, v.begin() + 1 + std::max(string.particles, 0));
    return run;
  }

  static std::vector<Real> listed(const std::vector<Real>& v, int first, int last) {
    if (first > last) return {};
    return {v.begin() + first, v.begin() + last + 1};
  }

  void run_one(const Run<Real>& run, const TimestepCard<Real>& timestep) {
    try {
      simulate(run, observers_, &progress_);
    } catch (const PrintIntervalZero&) {
      fail(timestep.print_interval_field,
           "IPRINT = 0: MOD(K,IPRINT) divides by zero after timestep 1, where the 1972 "
           "program dies; IPRINT must not be 0");
    }
  }

  DeckCards<Real> cards_;
  std::ostream& warnings_;
  ProgressMeter progress_;
  std::unique_ptr<Printout<Real>> printout_;
  std::unique_ptr<CsvTable<Real>> csv_;
  std::unique_ptr<EnergyLine<Real>> energy_;
  std::vector<Observer<Real>*> observers_;
  int runs_ = 0;
};

}  // namespace

void run_deck(fio::CardReader& cards, fio::Printer& printer, const DeckOptions& options,
              std::ostream& warnings) {
  if (options.precision == Precision::double_precision)
    DeckRunner<double>(cards, printer, options, warnings).run();
  else
    DeckRunner<float>(cards, printer, options, warnings).run();
}

}  // namespace solwave::core
