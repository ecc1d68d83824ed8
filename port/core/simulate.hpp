// The driver: joins a run's tension formula, the string model and the
// stepper, steps from t_0 to t_KMAX and calls the observers at t_0 and at
// every IPRINT-th timestep, as the 1972 program prints.
#pragma once

#include <stdexcept>
#include <vector>

#include "core/observer.hpp"
#include "core/run.hpp"
#include "core/string_state.hpp"

namespace solwave::core {

// IPRINT = 0: the program computes MOD(K,0) after the first step and dies.
// Thrown after the observers have seen t_0, as far as the program gets.
class PrintIntervalZero : public std::domain_error {
 public:
  PrintIntervalZero() : std::domain_error("IPRINT = 0: MOD(K,IPRINT) divides by zero") {}
};

// Returns the state at the end of the run (t_k, k = max(KMAX, 1)). With
// threads > 1 a long string is stepped on that many threads, to the same
// numbers (execution.hpp); a short one on one thread whatever threads says.
// With stop, throws RunStopped once stop->requested() (observer.hpp).
template <class Real>
StringState<Real> simulate(const RunSetup<Real>& run, const std::vector<Observer<Real>*>& observers,
                           ProgressObserver* progress = nullptr, int threads = 1,
                           const StopRequest* stop = nullptr);

extern template StringState<float> simulate(const RunSetup<float>&,
                                            const std::vector<Observer<float>*>&, ProgressObserver*,
                                            int, const StopRequest*);
extern template StringState<double> simulate(const RunSetup<double>&,
                                             const std::vector<Observer<double>*>&,
                                             ProgressObserver*, int, const StopRequest*);

}  // namespace solwave::core
