#include "runner.hpp"

#include <oneapi/tbb/global_control.h>
#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>

#include "engine/diagnostics.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/vtk.hpp"
#include "engine/stages/guards.hpp"

namespace sph::scenarios {

namespace fs = std::filesystem;

void check_output_folder(const fs::path& out, bool force) {
  if (fs::exists(out) && !force)
    throw BadInput(fmt::format("output folder {} exists: choose another --out or pass --force to overwrite it", out.string()));
}

void prepare_output_folder(const fs::path& out, bool force) {
  if (force && fs::exists(out)) fs::remove_all(out);
  fs::create_directories(out);
}

nlohmann::json params_json(const ParamSet& params) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, value] : params.values()) {
    const ParamSpec* spec = find_parameter(name);
    if (spec->type == ParamType::Choice || value == "auto") j[name] = value;
    else if (spec->type == ParamType::Flag) j[name] = value == "true";
    else if (spec->type == ParamType::Integer) j[name] = params.integer(name);
    else j[name] = params.real(name);
  }
  return j;
}

std::string params_toml(const ParamSet& params) {
  std::string toml = fmt::format("# sphdrop parameters of a run of scene {}, every value as used.\n"
                                 "# Repeat it with: sphdrop run {} --config THIS_FILE\n", params.scene(), params.scene());
  for (const auto& [name, value] : params.values()) {
    const ParamSpec* spec = find_parameter(name);
    if (spec->type == ParamType::Choice || value == "auto") toml += fmt::format("{} = \"{}\"\n", name, value);
    else toml += fmt::format("{} = {}\n", name, value);
  }
  return toml;
}

namespace {
nlohmann::json stages_json(const engine::TaskGraph& graph) {
  double total = 0.0;
  for (const auto& t : graph.times()) total += t.seconds;
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& t : graph.times())
    stages.push_back({{"name", t.name}, {"seconds", t.seconds}, {"calls", t.calls},
                      {"share", total > 0 ? t.seconds / total : 0.0}});
  return {{"stages", stages}, {"total_stage_seconds", total}};
}

void print_stage_table(const nlohmann::json& stages, double wall_time) {
  std::string table = fmt::format("{:<20} {:>10} {:>9} {:>7}\n", "stage", "seconds", "calls", "share");
  for (const auto& s : stages["stages"])
    table += fmt::format("{:<20} {:>10.3f} {:>9} {:>6.1f}%\n", s["name"].get<std::string>(),
                         s["seconds"].get<double>(), s["calls"].get<std::size_t>(), 100.0 * s["share"].get<double>());
  table += fmt::format("(stage times overlap where stages run concurrently; wall time of the run {:.3f} s)", wall_time);
  fmt::print("{}\n", table);
}

template <int D>
RunResult run_setup(SceneSetup<D> setup, ParamSet& params, const RunOptions& options) {
  const std::size_t fluid = setup.particles.count(engine::Kind::Fluid);
  const std::size_t wall = setup.particles.count(engine::Kind::Wall);
  engine::Simulation<D> sim(std::move(setup.particles), setup.model);
  if (setup.nan_step) sim.inject_nan_at_step(setup.nan_step);
  prepare_output_folder(options.out, options.force);
  engine::io::FrameSeries frames(options.out / "frames");

  RunResult result;
  nlohmann::json& summary = result.summary;
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  double next_sample = 0.0, next_frame = 0.0, next_log = 10.0;
  auto finished = [&] {
    if (setup.steps > 0) return sim.steps() >= setup.steps;
    if (sim.time() >= setup.t_end * (1.0 - 1e-12)) return true;
    for (const auto& probe : setup.probes)
      if (probe->finished(sim)) return true;
    return false;
  };
  auto sample_due = [&] {
    if (sim.time() + 1e-15 >= next_sample) {
      for (auto& probe : setup.probes) probe->sample(sim);
      next_sample += setup.sample_every;
    }
    if (setup.frame_every > 0 && sim.time() + 1e-15 >= next_frame) {
      frames.write<D>(sim.particles(), sim.time());
      next_frame += setup.frame_every;
    }
  };
  try {
    sample_due();
    while (!finished()) {
      sim.step();
      sample_due();
      if (!options.quiet && elapsed() > next_log) {
        spdlog::info("t = {:.4g} ms, step {}, dt = {:.3g} s ({})", 1e3 * sim.time(), sim.steps(),
                     sim.last_step().dt, engine::to_string(sim.last_step().limit));
        next_log += 10.0;
      }
    }
    for (auto& probe : setup.probes) probe->sample(sim);
  } catch (const engine::NumericalFailure& failure) {
    result.exit_code = 3;
    summary["failure"] = failure.what();
    spdlog::error("{}", failure.what());
  }
  const double wall_time = elapsed();

  summary["scene"] = params.scene();
  summary["dim"] = D;
  summary["particles"] = sim.particles().size();
  summary["fluid_particles"] = fluid;
  summary["wall_particles"] = wall;
  summary["steps"] = sim.steps();
  summary["sim_time_s"] = sim.time();
  summary["wall_time_s"] = wall_time;
  summary["threads"] = options.threads;
  summary["checksum"] = fmt::format("{:016x}", engine::checksum(sim.particles()));
  summary["neighbour_rebuilds"] = sim.rebuilds();
  summary["removed_particles"] = sim.removed();
  nlohmann::json limits = nlohmann::json::object();
  for (int c = 0; c < engine::criterion_count; ++c)
    if (sim.limit_counts()[c]) limits[std::string(engine::to_string(static_cast<engine::Criterion>(c)))] = sim.limit_counts()[c];
  summary["dt_limited_by"] = limits;
  summary["last_dt_s"] = sim.last_step().dt;
  summary["graph"] = sim.graph().node_names();
  summary["params"] = params_json(params);
  for (const auto& probe : setup.probes) probe->report(options.out, summary);

  const nlohmann::json stages = stages_json(sim.graph());
  engine::io::write_atomically(options.out / "stages.json", stages.dump(2) + "\n");
  engine::io::write_atomically(options.out / "params.toml", params_toml(params));
  engine::io::write_atomically(options.out / "summary.json", summary.dump(2) + "\n");
  if (!options.quiet) {
    print_stage_table(stages, wall_time);
    fmt::print("{} particles ({} fluid, {} wall), {} steps, {:.4g} ms simulated in {:.2f} s; outputs in {}\n",
               sim.particles().size(), fluid, wall, sim.steps(), 1e3 * sim.time(), wall_time, options.out.string());
  }
  return result;
}
}  // namespace

RunResult run_scene(const Scene& scene, ParamSet& params, const RunOptions& options) {
  check_output_folder(options.out, options.force);
  if (options.dim == 2) return run_setup<2>(scene.build2(params), params, options);
  return run_setup<3>(scene.build3(params), params, options);
}

}  // namespace sph::scenarios
