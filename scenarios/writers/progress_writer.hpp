#pragma once
// Writer: the run's progress, as a one-line display on a terminal (every 0.25 s of wall time) or a
// log line every 10 s otherwise, unless quiet; its rate and ETA count from the first step it saw.
// A quiet run has one too, so that a run and its resumption schedule the same operations.
#include "scenarios/run/operations.hpp"
#include "scenarios/run/run_clock.hpp"

namespace sph::scenarios {

template <int D>
class ProgressWriter final : public Writer<D> {
 public:
  ProgressWriter(const RunClock& clock, bool quiet, double t_end, std::size_t steps);
  void write(const engine::Simulation<D>& sim) override;
  void finish(const engine::Simulation<D>& sim) override;

 private:
  double done(const engine::Simulation<D>& sim) const;
  const RunClock& clock_;
  bool quiet_, tty_;
  double t_end_;
  std::size_t steps_;
  bool started_ = false, shown_ = false;
  double next_ = 0.0, wall_at_start_ = 0.0, done_at_start_ = 0.0;
  std::size_t steps_at_start_ = 0;
};

extern template class ProgressWriter<2>;
extern template class ProgressWriter<3>;

}  // namespace sph::scenarios
