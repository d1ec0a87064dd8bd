#include "summary_writer.hpp"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include "engine/diagnostics.hpp"
#include "engine/io/atomic_file.hpp"
#include "kernels/simd.hpp"
#include "scenarios/run/metrics.hpp"
#include "scenarios/run/params_file.hpp"
#include "scenarios/run/stage_table.hpp"

namespace sph::scenarios {

template <int D>
void SummaryWriter<D>::finish(const engine::Simulation<D>& sim) {
  const double wall_time = clock_.elapsed();
  nlohmann::json& s = summary_;
  if (end_.how == RunEnd::How::Interrupted) {
    s["interrupted"] = fmt::format("at step {} (t = {:.6g} s); resume with: sphdrop run --resume {}", sim.steps(),
                                   sim.time(), context_.out.string());
    spdlog::warn("interrupted {}", s["interrupted"].get<std::string>());
  }
  if (end_.how == RunEnd::How::Failed) s["failure"] = end_.failure;
  s["scene"] = params_.scene();
  s["dim"] = D;
  s["particles"] = sim.particles().size();
  s["fluid_particles"] = context_.fluid;
  s["wall_particles"] = context_.wall;
  s["steps"] = sim.steps();
  s["sim_time_s"] = sim.time();
  s["wall_time_s"] = wall_time;
  s["threads"] = context_.threads;
  s["build"] = {{"simd", kernels::simd_instruction_set()}, {"pair_batch_lanes", kernels::batch_lanes}};
  s["checksum"] = fmt::format("{:016x}", engine::checksum(sim.particles()));
  s["neighbour_rebuilds"] = sim.rebuilds();
  s["removed_particles"] = sim.removed();
  s["dt_limited_by"] = dt_limits_json(sim);
  s["last_dt_s"] = sim.last_step().dt;
  s["graph"] = sim.graph().node_names();
  s["performance"] = performance_json(sim, wall_time);
  s["final_state"] = final_state_json(sim);
  s["params"] = params_json(params_);
  schedule_.report(context_.out, s);

  const nlohmann::json stages = stages_json(sim.graph());
  engine::io::write_atomically(context_.out / "stages.json", stages.dump(2) + "\n");
  engine::io::write_atomically(context_.out / "params.toml", params_toml(params_));
  engine::io::write_atomically(context_.out / "summary.json", s.dump(2) + "\n");
  if (!context_.quiet) {
    print_stage_table(stages, wall_time);
    fmt::print("{} particles ({} fluid, {} wall), {} steps, {:.4g} ms simulated in {:.2f} s; outputs in {}\n",
               sim.particles().size(), context_.fluid, context_.wall, sim.steps(), 1e3 * sim.time(), wall_time,
               context_.out.string());
  }
}

template class SummaryWriter<2>;
template class SummaryWriter<3>;

}  // namespace sph::scenarios
