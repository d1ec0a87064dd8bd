#pragma once
// Writer, once at the end of a run however it ended: summary.json (the INTERFACE.md fields, the
// run's metrics and every operation's report, whose own files go beside it), stages.json,
// params.toml, and on the console the stage table and a closing line.
#include <filesystem>

#include "scenarios/run/run_clock.hpp"
#include "scenarios/run/run_loop.hpp"
#include "scenarios/parameters.hpp"

namespace sph::scenarios {

struct SummaryContext {
  std::filesystem::path out;
  bool quiet = false;
  int threads = 0;
  std::size_t fluid = 0, wall = 0;  // particles the run started with
};

template <int D>
class SummaryWriter final : public Writer<D> {
 public:
  SummaryWriter(SummaryContext context, const ParamSet& params, const Schedule<D>& schedule, const RunClock& clock,
                const RunEnd& end, nlohmann::json& summary)
      : context_(std::move(context)), params_(params), schedule_(schedule), clock_(clock), end_(end), summary_(summary) {}
  void write(const engine::Simulation<D>&) override {}
  void finish(const engine::Simulation<D>& sim) override;

 private:
  SummaryContext context_;
  const ParamSet& params_;
  const Schedule<D>& schedule_;
  const RunClock& clock_;
  const RunEnd& end_;
  nlohmann::json& summary_;
};

extern template class SummaryWriter<2>;
extern template class SummaryWriter<3>;

}  // namespace sph::scenarios
