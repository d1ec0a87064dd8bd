#pragma once
// Writer: a checkpoint (scenarios/run/checkpoint.hpp) when its trigger says, and one more when the
// run was interrupted, so that it resumes from the step it stopped at.
#include "scenarios/run/checkpoint.hpp"
#include "scenarios/run/run_clock.hpp"
#include "scenarios/run/run_loop.hpp"

namespace sph::scenarios {

template <int D>
class CheckpointWriter final : public Writer<D> {
 public:
  CheckpointWriter(std::filesystem::path out, const ParamSet& params, const Schedule<D>& schedule,
                   const RunClock& clock, const RunEnd& end)
      : out_(std::move(out)), params_(params), schedule_(schedule), clock_(clock), end_(end) {}
  void write(const engine::Simulation<D>& sim) override {
    write_checkpoint<D>(out_, params_, sim, schedule_, clock_.elapsed());
  }
  void finish(const engine::Simulation<D>& sim) override {
    if (end_.how == RunEnd::How::Interrupted) write(sim);
  }

 private:
  std::filesystem::path out_;
  const ParamSet& params_;
  const Schedule<D>& schedule_;
  const RunClock& clock_;
  const RunEnd& end_;
};

}  // namespace sph::scenarios
