// What the driver reports to: the printout, the CSV table, the energy line.
// Observers are called once per run and once per printed timestep, never
// per particle, so a virtual call costs nothing that matters.
#pragma once

#include <cstddef>

#include "core/run.hpp"
#include "core/string_state.hpp"

namespace solwave::core {

template <class Real>
class Observer {
 public:
  virtual ~Observer() = default;
  // Before the first step, with the run as it will be simulated.
  virtual void begin_run(const RunSetup<Real>& /*run*/) {}
  // At t_0 and at every printed timestep t_k: the state after step k.
  virtual void observe(const RunSetup<Real>& run, const StringState<Real>& state) = 0;
};

// What the driver tells of every step, not only of the printed ones: for a
// progress meter (deck/progress.hpp). Called once a step, so it should be
// cheap; a run without one makes no call.
class ProgressObserver {
 public:
  virtual ~ProgressObserver() = default;
  virtual void begin_run(int run_number, long timesteps, std::size_t particles) = 0;
  virtual void timestep(long k) = 0;  // after step k
  virtual void end_run() = 0;
};

// The caller's wish to stop a run before its end (the command's termination
// signal). The driver asks after every step, and the stepper between blocks
// of particles where a step is slow (a historical machine's REAL, whose every
// operation is exact arithmetic cut to the machine's digits), so that a run
// stops within milliseconds of the request whatever its N, its arithmetic
// and its IPRINT. Asked on the calling thread only.
class StopRequest {
 public:
  virtual ~StopRequest() = default;
  virtual bool requested() const = 0;
};

// Thrown by the driver (and the literal engine) when the StopRequest says
// so, after the step in hand: nothing is observed after it, so what was
// printed ends with a whole record.
struct RunStopped {};

}  // namespace solwave::core
