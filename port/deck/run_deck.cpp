// The deck front end: walks the 1972 program's cards (deck/deck_walk.hpp)
// and runs each run they describe.
#include "deck/run_deck.hpp"

#include <algorithm>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "deck/blowup_watch.hpp"
#include "deck/csv_table.hpp"
#include "deck/deck_cards.hpp"
#include "deck/deck_walk.hpp"
#include "deck/energy.hpp"
#include "deck/printout.hpp"
#include "deck/progress.hpp"
#include "core/simulate.hpp"
#include "fortran_io/deck_error.hpp"
#include "arith/historical_float.hpp"

namespace solwave::core {

namespace {

template <class Real>
class DeckRunner : private DeckVisitor<Real> {
 public:
  DeckRunner(fio::CardReader& cards, fio::Printer& printer, const DeckOptions& options,
             std::ostream& warnings)
      : cards_(cards),
        warnings_(warnings),
        progress_(warnings, options.progress),
        progress_enabled_(options.progress),
        threads_(options.threads),
        stop_(options.stop) {
    if (options.format == TableFormat::printout) {
      printout_ = std::make_unique<PrintoutWriter<Real>>(printer);
      observers_.push_back(printout_.get());
    } else if (options.format == TableFormat::csv) {
      csv_ = std::make_unique<CsvTable<Real>>(printer, options.energy);
      observers_.push_back(csv_.get());
    }
    if (options.energy && options.format != TableFormat::csv) {
      energy_ = std::make_unique<EnergyLine<Real>>(printer);
      observers_.push_back(energy_.get());
    }
    if (options.blowup_warnings) {
      blowups_ = std::make_unique<BlowupWatch<Real>>(cards.deck_name(), printer.dialect(),
                                                     options.format == TableFormat::csv, warnings);
      observers_.push_back(blowups_.get());
    }
    if constexpr (std::is_same_v<Real, float>)
      if (options.observer) observers_.push_back(options.observer);
  }

  void run() { walk_deck(cards_, *this); }

 private:
  void warn(const fio::FieldLocation& field, const std::string& message) {
    warnings_ << cards_.cards().deck_name() << ':' << field.card << ':' << field.first_column
              << ": warning: " << message << '\n';
  }

  [[noreturn]] void fail(const fio::FieldLocation& field, const std::string& message) {
    throw fio::DeckError(cards_.cards().deck_name(), field.card, field.first_column, message);
  }

  void report(const std::vector<ProgramLimit>& limits) {
    for (const ProgramLimit& limit : limits)
      if (limit.stops) fail(limit.field, limit.message);
    for (const ProgramLimit& limit : limits) warn(limit.field, limit.message);
  }

  void string(const StringCard& string) override {
    if (printout_) printout_->page_eject();
    report(string_limits(string));
  }

  void velocity_ranges(const StringCard&, const VelocityCard& ranges) override {
    report(velocity_limits(ranges));
  }

  void run(const ConstantsCard<Real>& constants, const StringCard& string,
           const TimestepCard<Real>& timestep, const VelocityCard& ranges,
           const std::vector<Real>& v) override {
    run_one(make_run(constants, string, timestep, ranges, v), timestep);
  }

  // Describes the run from its cards.
  RunSetup<Real> make_run(const ConstantsCard<Real>& constants, const StringCard& string,
                          const TimestepCard<Real>& timestep, const VelocityCard& ranges,
                          const std::vector<Real>& v) {
    const int jv = ranges.jv, jv2 = ranges.jv2;
    RunSetup<Real> run;
    run.number = ++runs_;
    run.particles = string.particles;
    run.string = {constants.mass, constants.gravity, constants.viscosity, constants.segment,
                  constants.reference_tension};
    run.tension_formula = string.tension_formula;
    run.eps = timestep.eps;
    run.timestep = timestep.timestep;
    run.timesteps = timestep.timesteps;
    run.print_interval = timestep.print_interval;
    run.listed_velocities = {listed(v, 2, jv), listed(v, jv2, kSecondVelocitiesLast)};
    // Index I is particle I-1.
    run.initial_velocity.assign(v.begin() + 1, v.begin() + 1 + std::max(string.particles, 0));
    return run;
  }

  static std::vector<Real> listed(const std::vector<Real>& v, int first, int last) {
    if (first > last) return {};
    return {v.begin() + first, v.begin() + last + 1};
  }

  void run_one(const RunSetup<Real>& run, const TimestepCard<Real>& timestep) {
    try {
      simulate(run, observers_, progress_enabled_ ? &progress_ : nullptr, threads_, stop_);
    } catch (const PrintIntervalZero&) {
      fail(timestep.print_interval_field, print_interval_zero_message());
    }
  }

  DeckCards<Real> cards_;
  std::ostream& warnings_;
  ProgressMeter progress_;
  bool progress_enabled_;
  int threads_;
  const StopRequest* stop_;
  std::unique_ptr<PrintoutWriter<Real>> printout_;
  std::unique_ptr<CsvTable<Real>> csv_;
  std::unique_ptr<EnergyLine<Real>> energy_;
  std::unique_ptr<BlowupWatch<Real>> blowups_;
  std::vector<Observer<Real>*> observers_;
  int runs_ = 0;
};

}  // namespace

void run_deck(fio::CardReader& cards, fio::Printer& printer, const DeckOptions& options,
              std::ostream& warnings) {
  if (options.precision == Precision::double_precision) {
    DeckRunner<double>(cards, printer, options, warnings).run();
  } else if (options.precision == Precision::historical) {
    const arith::ModelScope machine(options.arithmetic);
    DeckRunner<arith::HistoricalFloat>(cards, printer, options, warnings).run();
  } else {
    DeckRunner<float>(cards, printer, options, warnings).run();
  }
}

}  // namespace solwave::core
