#pragma once
// The run loop: steps the simulation until the run is over, with its operations after each step.
#include <string>

#include "schedule.hpp"

namespace sph::scenarios {

// How a run ended, for the writers that write its end (the summary, an interrupt's checkpoint).
struct RunEnd {
  enum class How { Finished, Interrupted, Failed } how = How::Finished;
  std::string failure;  // the numerical failure's message
};

// When a run is over: a fixed number of steps, or t_end.
struct StopRule {
  double t_end = 0.0;     // s
  std::size_t steps = 0;  // > 0: exactly this many steps instead
  template <int D>
  bool reached(const engine::Simulation<D>& sim) const {
    if (steps > 0) return sim.steps() >= steps;
    return sim.time() >= t_end * (1.0 - 1e-12);
  }
};

// Runs to the stop rule, an analyzer's end or SIGINT (scenarios/run/interrupt.hpp); a fresh run
// first lets its operations act on the initial state, a finished one samples its end.
// Numerical failures propagate.
template <int D>
RunEnd::How run_loop(engine::Simulation<D>& sim, Schedule<D>& schedule, const StopRule& stop, bool fresh,
                     bool (*interrupted)()) {
  if (fresh) schedule.run_due(sim);
  while (!stop.reached(sim) && !schedule.analyzers_finished(sim)) {
    sim.step();
    schedule.run_due(sim);
    if (interrupted()) return RunEnd::How::Interrupted;
  }
  schedule.sample_all(sim);
  return RunEnd::How::Finished;
}

}  // namespace sph::scenarios
