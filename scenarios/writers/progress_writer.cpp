#include "progress_writer.hpp"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <unistd.h>

#include <algorithm>

namespace sph::scenarios {

template <int D>
ProgressWriter<D>::ProgressWriter(const RunClock& clock, bool quiet, double t_end, std::size_t steps)
    : clock_(clock), quiet_(quiet), tty_(::isatty(2)), t_end_(t_end), steps_(steps) {}

template <int D>
double ProgressWriter<D>::done(const engine::Simulation<D>& sim) const {
  return steps_ > 0 ? static_cast<double>(sim.steps()) / steps_ : sim.time() / t_end_;
}

template <int D>
void ProgressWriter<D>::write(const engine::Simulation<D>& sim) {
  if (quiet_) return;
  const double wall = clock_.elapsed();
  if (!started_) started_ = true, steps_at_start_ = sim.steps(), wall_at_start_ = wall, done_at_start_ = done(sim);
  if (wall < next_) return;
  next_ = wall + (tty_ ? 0.25 : 10.0);
  const double fraction = done(sim);
  const double rate = (sim.steps() - steps_at_start_) / std::max(wall - wall_at_start_, 1e-9);
  const double eta =
      fraction > 0 ? (wall - wall_at_start_) * (1 - fraction) / std::max(fraction - done_at_start_, 1e-12) : 0.0;
  const std::string line = fmt::format("t = {:.4g} ms ({:.1f}%), step {}, {:.0f} steps/s, ETA {:.0f} s, dt = {:.3g} s ({})",
                                       1e3 * sim.time(), 100 * fraction, sim.steps(), rate, eta, sim.last_step().dt,
                                       engine::to_string(sim.last_step().limit));
  if (tty_) fmt::print(stderr, "\r{:<110}", line), shown_ = true;
  else spdlog::info("{}", line);
}

template <int D>
void ProgressWriter<D>::finish(const engine::Simulation<D>&) {
  if (shown_) fmt::print(stderr, "\n");
}

template class ProgressWriter<2>;
template class ProgressWriter<3>;

}  // namespace sph::scenarios
