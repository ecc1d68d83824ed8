// What the driver reports to: the printout, the CSV table, the energy line.
// Observers are called once per run and once per printed timestep, never
// per particle, so a virtual call costs nothing that matters.
#pragma once

#include "core/run.hpp"
#include "core/string_state.hpp"

namespace solwave::core {

template <class Real>
class Observer {
 public:
  virtual ~Observer() = default;
  // Before the first step, with the run as it will be simulated.
  virtual void begin_run(const Run<Real>& /*run*/) {}
  // At t_0 and at every printed timestep t_k: the state after step k.
  virtual void observe(const Run<Real>& run, const StringState<Real>& state) = 0;
};

}  // namespace solwave::core
