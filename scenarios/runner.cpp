#include "runner.hpp"

#include <oneapi/tbb/global_control.h>
#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <fstream>
#include <limits>
#include <cmath>

#include "engine/diagnostics.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/vtk.hpp"
#include "engine/memory_estimate.hpp"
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

// Written with fmt, not toml++: toml++ 3.3 prints every double at 17 significant digits (0.05 as
// 0.050000000000000003), where fmt's shortest form reads back to the same double and to a person.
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
// Throughput, for setting beside other codes: particle-steps per second, neighbours within the
// pressure kernel's support per fluid particle (and within the cohesion kernel's, if any), and
// the pair interactions per second of the pairwise loops at the final state's neighbour counts.
template <int D>
nlohmann::json performance_json(const engine::Simulation<D>& sim, double wall_time) {
  const auto& p = sim.particles();
  const auto& list = sim.neighbours();
  const double narrow2 = std::pow(sim.model().narrow_support(), 2), wide2 = std::pow(sim.model().wide_support(), 2);
  double near = 0, wide = 0, fluid = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != engine::Kind::Fluid) continue;
    fluid += 1;
    for (auto j : list.of(i, engine::Segment::Near)) near += (p.position[i] - p.position[j]).squaredNorm() < narrow2;
    if (sim.model().cohesion)
      for (auto j : list.of(i, engine::Segment::FluidWide)) wide += (p.position[i] - p.position[j]).squaredNorm() < wide2;
  }
  const double steps = static_cast<double>(sim.steps());
  return {{"particle_steps_per_s", wall_time > 0 ? p.size() * steps / wall_time : 0.0},
          {"neighbours_per_fluid_particle", fluid > 0 ? near / fluid : 0.0},
          {"cohesion_neighbours_per_fluid_particle", fluid > 0 ? wide / fluid : 0.0},
          {"pairs_per_s", wall_time > 0 ? (near + wide) * steps / wall_time : 0.0}};
}

// The final state's health: the largest relative density error of a fluid particle, the closest
// fluid pair over dx, the fraction of fluid particles with a fluid neighbour closer than dx/2
// (clumped: one close pair can be a transient collision, many are the pairing instability), the
// largest speed.
template <int D>
nlohmann::json final_state_json(const engine::Simulation<D>& sim) {
  const auto& p = sim.particles();
  const auto& list = sim.neighbours();
  const double half_dx2 = 0.25 * sim.model().dx * sim.model().dx;
  double density_error = 0, closest2 = std::numeric_limits<double>::infinity(), speed2 = 0, fluid = 0, clumped = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != engine::Kind::Fluid) continue;
    density_error = std::max(density_error, std::abs(p.density[i] / sim.model().rho0 - 1.0));
    speed2 = std::max(speed2, p.velocity[i].squaredNorm());
    double nearest2 = std::numeric_limits<double>::infinity();
    for (auto j : list.of(i, engine::Segment::FluidNear)) nearest2 = std::min(nearest2, (p.position[i] - p.position[j]).squaredNorm());
    closest2 = std::min(closest2, nearest2);
    fluid += 1, clumped += nearest2 < half_dx2;
  }
  return {{"max_density_error", density_error},
          {"min_pair_distance_over_dx", std::isfinite(closest2) ? nlohmann::json(std::sqrt(closest2) / sim.model().dx) : nlohmann::json(nullptr)},
          {"clumped_fraction", fluid > 0 ? clumped / fluid : 0.0},
          {"max_speed_m_per_s", std::sqrt(speed2)}};
}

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

std::atomic<bool> interrupted{false};
extern "C" void on_interrupt(int) { interrupted.store(true); }

constexpr const char* checkpoint_magic = "sphdrop-checkpoint-2";

// The loop's own state, carried by checkpoints with the simulation's and the probes'.
struct LoopState {
  double next_sample = 0.0, next_frame = 0.0;
  double wall_time_before = 0.0;  // s spent in earlier, interrupted parts of the run
  double next_checkpoint = 0.0;
};

template <int D>
void write_checkpoint(const std::filesystem::path& out, const ParamSet& params, const engine::Simulation<D>& sim,
                      const SceneSetup<D>& setup, const LoopState& loop, const engine::io::FrameSeries& frames,
                      double wall_time) {
  engine::io::BinaryWriter w;
  w.put(std::string(checkpoint_magic));
  w.put(params.scene());
  w.put(static_cast<int>(D));
  w.put(params_toml(params));
  LoopState saved = loop;
  saved.wall_time_before = wall_time;
  w.put(saved);
  w.put(frames.entries());
  sim.save(w);
  for (const auto& probe : setup.probes) probe->save(w);
  std::vector<double> seconds;
  std::vector<std::size_t> calls;
  for (const auto& t : sim.graph().times()) seconds.push_back(t.seconds), calls.push_back(t.calls);
  w.put(seconds), w.put(calls);
  engine::io::write_atomically(out / "checkpoint.bin", w.bytes());
}

template <int D>
void read_checkpoint(engine::io::BinaryReader& r, engine::Simulation<D>& sim, SceneSetup<D>& setup, LoopState& loop,
                     engine::io::FrameSeries& frames) {
  r.get(loop);
  std::vector<std::pair<double, std::string>> entries;
  r.get(entries);
  frames.restore(entries);
  sim.load(r);
  for (auto& probe : setup.probes) probe->load(r);
  std::vector<double> seconds;
  std::vector<std::size_t> calls;
  r.get(seconds), r.get(calls);
  sim.graph().restore_times(seconds, calls);
  if (!r.at_end()) throw std::runtime_error("checkpoint has unexpected trailing data");
}

// A one-line progress display on a terminal, log lines every 10 s otherwise.
class Progress {
 public:
  Progress(bool quiet, double t_end, std::size_t steps) : quiet_(quiet), tty_(::isatty(2)), t_end_(t_end), steps_(steps) {}
  template <int D>
  void update(const engine::Simulation<D>& sim, double wall) {
    if (quiet_ || wall < next_) return;
    next_ = wall + (tty_ ? 0.25 : 10.0);
    const double done = steps_ > 0 ? static_cast<double>(sim.steps()) / steps_ : sim.time() / t_end_;
    const double rate = (sim.steps() - steps_at_start_) / std::max(wall - wall_at_start_, 1e-9);
    const double eta = done > 0 ? (wall - wall_at_start_) * (1 - done) / std::max(done - done_at_start_, 1e-12) : 0.0;
    const std::string line = fmt::format("t = {:.4g} ms ({:.1f}%), step {}, {:.0f} steps/s, ETA {:.0f} s, dt = {:.3g} s ({})",
                                         1e3 * sim.time(), 100 * done, sim.steps(), rate, eta, sim.last_step().dt,
                                         engine::to_string(sim.last_step().limit));
    if (tty_) fmt::print(stderr, "\r{:<110}", line), shown_ = true;
    else spdlog::info("{}", line);
  }
  template <int D>
  void start(const engine::Simulation<D>& sim, double wall) {
    steps_at_start_ = sim.steps(), wall_at_start_ = wall;
    done_at_start_ = steps_ > 0 ? static_cast<double>(sim.steps()) / steps_ : sim.time() / t_end_;
  }
  void finish() {
    if (shown_) fmt::print(stderr, "\n");
  }

 private:
  bool quiet_, tty_;
  double t_end_;
  std::size_t steps_;
  double next_ = 0.0, wall_at_start_ = 0.0, done_at_start_ = 0.0;
  std::size_t steps_at_start_ = 0;
  bool shown_ = false;
};

template <int D>
RunResult run_setup(SceneSetup<D> setup, ParamSet& params, const RunOptions& options,
                    engine::io::BinaryReader* resume) {
  const std::size_t fluid = setup.particles.count(engine::Kind::Fluid);
  const std::size_t wall = setup.particles.count(engine::Kind::Wall);
  engine::Simulation<D> sim(std::move(setup.particles), setup.model);
  if (setup.nan_step) sim.inject_nan_at_step(setup.nan_step);
  engine::io::FrameSeries frames(options.out / "frames");
  LoopState loop;
  if (resume) read_checkpoint<D>(*resume, sim, setup, loop, frames);
  else prepare_output_folder(options.out, options.force);

  RunResult result;
  nlohmann::json& summary = result.summary;
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return loop.wall_time_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  auto finished = [&] {
    if (setup.steps > 0) return sim.steps() >= setup.steps;
    if (sim.time() >= setup.t_end * (1.0 - 1e-12)) return true;
    for (const auto& probe : setup.probes)
      if (probe->finished(sim)) return true;
    return false;
  };
  auto sample_due = [&] {
    if (sim.time() + 1e-15 >= loop.next_sample) {
      for (auto& probe : setup.probes) probe->sample(sim);
      loop.next_sample += setup.sample_every;
    }
    if (setup.frame_every > 0 && sim.time() + 1e-15 >= loop.next_frame) {
      frames.write<D>(sim.particles(), sim.time());
      loop.next_frame += setup.frame_every;
    }
  };
  if (options.checkpoint_every > 0 && !resume) loop.next_checkpoint = options.checkpoint_every;
  interrupted.store(false);
  const auto previous_handler = std::signal(SIGINT, on_interrupt);
  Progress progress(options.quiet, setup.t_end, setup.steps);
  progress.start(sim, elapsed());
  try {
    if (!resume) sample_due();
    while (!finished()) {
      sim.step();
      sample_due();
      progress.update(sim, elapsed());
      if (options.checkpoint_every > 0 && sim.time() >= loop.next_checkpoint) {
        loop.next_checkpoint += options.checkpoint_every;
        write_checkpoint<D>(options.out, params, sim, setup, loop, frames, elapsed());
      }
      if (interrupted.load()) break;
    }
    if (interrupted.load()) {
      write_checkpoint<D>(options.out, params, sim, setup, loop, frames, elapsed());
      result.exit_code = 1;
      summary["interrupted"] = fmt::format("at step {} (t = {:.6g} s); resume with: sphdrop run --resume {}",
                                           sim.steps(), sim.time(), options.out.string());
    } else {
      for (auto& probe : setup.probes) probe->sample(sim);
    }
  } catch (const engine::NumericalFailure& failure) {
    result.exit_code = 3;
    summary["failure"] = failure.what();
    progress.finish();
    spdlog::error("{}", failure.what());
  }
  std::signal(SIGINT, previous_handler);
  progress.finish();
  if (summary.contains("interrupted")) spdlog::warn("interrupted {}", summary["interrupted"].get<std::string>());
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
  summary["performance"] = performance_json(sim, wall_time);
  summary["final_state"] = final_state_json(sim);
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

ParamSet without_relaxation(const ParamSet& params) {
  ParamSet layout = params;
  if (layout.has("relax_time")) layout.set("relax_time", "0");
  return layout;
}

namespace {
template <int D>
engine::MemoryEstimate estimate_run(const Scene& scene, const ParamSet& params) {
  ParamSet layout = without_relaxation(params);
  const SceneSetup<D> setup = [&] {
    if constexpr (D == 2) return scene.build2(layout);
    else return scene.build3(layout);
  }();
  return engine::estimate_memory<D>(setup.particles.count(engine::Kind::Fluid), setup.particles.count(engine::Kind::Wall),
                                    setup.model);
}
}  // namespace

RunResult run_scene(const Scene& scene, ParamSet& params, const RunOptions& options) {
  if (!options.dry_run) check_output_folder(options.out, options.force);
  const engine::MemoryEstimate estimate =
      options.dim == 2 ? estimate_run<2>(scene, params) : estimate_run<3>(scene, params);
  const auto available = engine::available_memory();
  if (options.dry_run) {
    fmt::print("{}", engine::describe(estimate, available));
    return {};
  }
  if (available && estimate.total_bytes() > *available)
    throw BadInput(fmt::format("the run would need about {:.2f} GB and {:.2f} GB is available: choose a coarser dx "
                               "(`sphdrop run {} --dry-run` prints the estimate; SPHDROP_MEMORY_LIMIT sets the limit)",
                               estimate.total_bytes() / 1e9, *available / 1e9, params.scene()));
  if (options.dim == 2) return run_setup<2>(scene.build2(params), params, options, nullptr);
  return run_setup<3>(scene.build3(params), params, options, nullptr);
}

CheckpointHeader read_checkpoint_header(const std::filesystem::path& folder, std::string& bytes) {
  const auto path = folder / "checkpoint.bin";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BadInput(fmt::format("--resume {}: no checkpoint.bin there", folder.string()));
  bytes.assign(std::istreambuf_iterator<char>(in), {});
  engine::io::BinaryReader r(bytes);
  CheckpointHeader h;
  std::string magic;
  try {
    r.get(magic);
    if (magic != checkpoint_magic) throw std::runtime_error("not a checkpoint");
    r.get(h.scene), r.get(h.dim), r.get(h.params_toml);
  } catch (const std::exception&) {
    throw BadInput(fmt::format("--resume {}: checkpoint.bin is not a sphdrop checkpoint of this version", folder.string()));
  }
  return h;
}

RunResult resume_scene(const Scene& scene, ParamSet& params, const RunOptions& options, const std::string& checkpoint) {
  engine::io::BinaryReader r(checkpoint);
  CheckpointHeader skipped;
  std::string magic;
  r.get(magic), r.get(skipped.scene), r.get(skipped.dim), r.get(skipped.params_toml);
  // The scene is rebuilt for its model and probes; its particles are replaced by the checkpoint's,
  // so the drop's relaxation is skipped.
  ParamSet build_params = without_relaxation(params);
  if (options.dim == 2) return run_setup<2>(scene.build2(build_params), params, options, &r);
  return run_setup<3>(scene.build3(build_params), params, options, &r);
}

}  // namespace sph::scenarios
