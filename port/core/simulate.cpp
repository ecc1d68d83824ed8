#include "core/simulate.hpp"

#include <algorithm>
#include <optional>

#include "core/adams_bashforth_stepper.hpp"
#include "core/string_model.hpp"
#include "arith/historical_float.hpp"

namespace solwave::core {

namespace {

template <class Real>
void notify(const std::vector<Observer<Real>*>& observers, const RunSetup<Real>& run,
            const StringState<Real>& state) {
  for (Observer<Real>* observer : observers) observer->observe(run, state);
}

}  // namespace

template <class Real>
StringState<Real> simulate(const RunSetup<Real>& run, const std::vector<Observer<Real>*>& observers,
                           ProgressObserver* progress, int threads, const StopRequest* stop) {
  StringState<Real> state = initial_state(run);
  for (Observer<Real>* observer : observers) observer->begin_run(run);
  notify(observers, run, state);  // TIMESTEP 0
  if (run.print_interval == 0) throw PrintIntervalZero();

  if (progress) progress->begin_run(run.number, run.timesteps, state.particles());
  // Threads only where each has enough particles to be worth its join.
  std::optional<WorkerPool> pool;
  const auto useful = static_cast<int>(state.particles() / kParticlesPerThread);
  if (std::min(threads, useful) > 1) pool.emplace(std::min(threads, useful));
  with_tension(run, [&](auto tension) {
    StringModel<Real, decltype(tension)> model(run.string, tension);
    AdamsBashforthStepper<Real> stepper(run.timestep, ParallelExecution(pool ? &*pool : nullptr),
                                        stop);
    do {  // statements 39 to 180
      stepper.do_step(model, state);
      // Before the state is observed: a step the stepper cut short for the
      // request is never printed.
      if (stop && stop->requested()) throw RunStopped();
      if (state.timestep % run.print_interval == 0) notify(observers, run, state);
      if (progress) progress->timestep(state.timestep);
    } while (state.timestep < run.timesteps);
  });
  if (progress) progress->end_run();
  return state;
}

template StringState<float> simulate(const RunSetup<float>&, const std::vector<Observer<float>*>&,
                                     ProgressObserver*, int, const StopRequest*);
template StringState<double> simulate(const RunSetup<double>&,
                                      const std::vector<Observer<double>*>&, ProgressObserver*, int,
                                      const StopRequest*);
// A historical machine's REAL (arith/): the run_deck's --arithmetic.
template StringState<arith::HistoricalFloat> simulate(
    const RunSetup<arith::HistoricalFloat>&, const std::vector<Observer<arith::HistoricalFloat>*>&,
    ProgressObserver*, int, const StopRequest*);

}  // namespace solwave::core
