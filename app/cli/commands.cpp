#include "commands.hpp"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <toml++/toml.h>

#include "app/plot_script.hpp"
#include "engine/simulation.hpp"
#include "scenarios/calibrations.hpp"
#include "scenarios/runner.hpp"

namespace sph::app::cli {

using scenarios::BadInput;

int guarded(const std::function<int()>& command) {
  try {
    return command();
  } catch (const BadInput& e) {
    std::cerr << "sphdrop: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sphdrop: error: " << e.what() << "\n";
    return 1;
  }
}

int list_scenes(std::ostream& out) {
  for (const auto& s : scenarios::scene_registry()) {
    const auto info = s->info();
    std::string dims;
    for (int d : info.dims) dims += (dims.empty() ? "" : ",") + std::to_string(d) + "D";
    out << fmt::format("{:<14} {:<6} {}\n", info.name, dims, info.description);
  }
  return 0;
}

int list_parameters(std::ostream& out) {
  for (const auto& s : scenarios::parameter_registry()) {
    std::string range;
    if (s.type == scenarios::ParamType::Choice)
      for (auto c : s.choices) range += (range.empty() ? "" : "|") + std::string(c);
    else if (s.type == scenarios::ParamType::Flag) range = "true|false";
    else range = fmt::format("{}{:g}, {:g}]{}", s.min_open ? "(" : "[", s.min, s.max, s.allow_auto ? " or auto" : "");
    out << fmt::format("{:<20} {:<14} {:<22} {}\n", s.name, s.unit.empty() ? "-" : std::string(s.unit), range, s.help);
  }
  return 0;
}

namespace {
// Sets every key of a TOML table as a parameter (numbers, strings and booleans).
void apply_toml(const toml::table& table, const std::string& path, scenarios::ParamSet& params) {
  for (const auto& [key, node] : table) {
    std::string value;
    if (auto s = node.value<std::string>(); s && node.is_string()) value = *s;
    else if (node.is_integer()) value = std::to_string(*node.value<std::int64_t>());
    else if (node.is_floating_point()) value = fmt::format("{:.17g}", *node.value<double>());
    else if (node.is_boolean()) value = *node.value<bool>() ? "true" : "false";
    else throw BadInput(fmt::format("--config {}: parameter {} must be a number, string or boolean", path, key.str()));
    params.set(key.str(), value);
  }
}

void apply_config(const std::string& path, scenarios::ParamSet& params) {
  try {
    apply_toml(toml::parse_file(path), path, params);
  } catch (const toml::parse_error& e) {
    throw BadInput(fmt::format("--config {}: {} (line {})", path, e.description(), e.source().begin.line));
  }
}
}  // namespace

SceneRequest resolve_request(const CommonOptions& options) {
  if (!options.calibrations.empty()) scenarios::set_user_calibrations(options.calibrations);
  const scenarios::Scene* scene = scenarios::find_scene(options.scene);
  if (!scene) {
    std::string names;
    for (const auto& s : scenarios::scene_registry()) names += (names.empty() ? "" : ", ") + s->info().name;
    throw BadInput(fmt::format("unknown scene '{}' (scenes: {})", options.scene, names));
  }
  const auto info = scene->info();
  const int dim = options.dim ? options.dim : scene->default_dim();
  if (std::find(info.dims.begin(), info.dims.end(), dim) == info.dims.end())
    throw BadInput(fmt::format("scene {} does not support --dim {}", info.name, dim));
  SceneRequest request{scene, dim, scene->parameters(dim)};
  if (!options.config.empty()) apply_config(options.config, request.params);
  for (const auto& a : options.assignments) {
    const auto [key, value] = scenarios::split_assignment(a);
    request.params.set(key, value);
  }
  return request;
}

int plot_command(const std::string& folder) {
  if (!std::filesystem::is_directory(folder)) throw BadInput(fmt::format("plot: no output folder {}", folder));
  return run_plot_script("plot_run.py", {folder}, /*quiet=*/false);
}

studies::StudyOptions study_options(const CommonOptions& options, const std::string& name, const std::string& scene) {
  CommonOptions as_scene = options;
  as_scene.scene = scene;
  const SceneRequest request = resolve_request(as_scene);  // validates --dim, --config, --set
  studies::StudyOptions study;
  study.out = options.out.empty() ? "out/" + name : options.out;
  study.dim = request.dim;
  study.force = options.force;
  study.quiet = options.quiet;
  study.threads = options.threads;
  study.calibrations = options.calibrations.empty() ? "" : std::filesystem::absolute(options.calibrations);
  const scenarios::ParamSet defaults = request.scene->parameters(request.dim);
  for (const auto& [key, value] : request.params.values())
    if (!defaults.has(key) || defaults.values().at(key).text != value.text) study.common.emplace_back(key, value.text);
  return study;
}

int print_graph(const CommonOptions& options, std::ostream& out) {
  SceneRequest request = resolve_request(options);
  // The graph depends on the model alone (building a scene runs no simulation).
  auto print = [&](const auto& setup) {
    using Setup = std::decay_t<decltype(setup)>;
    constexpr int D = decltype(Setup::particles)::dimension;
    const engine::Simulation<D> sim(engine::Particles<D>{}, setup.model);
    for (const auto& name : sim.graph().node_names()) out << "node: " << name << "\n";
    for (const auto& [from, to] : sim.graph().edges()) out << "edge: " << from << " -> " << to << "\n";
  };
  if (request.dim == 2) print(request.scene->build2(request.params));
  else print(request.scene->build3(request.params));
  return 0;
}

namespace {
scenarios::RunOptions run_options(const CommonOptions& options, std::filesystem::path out, int dim) {
  scenarios::RunOptions run;
  run.out = std::move(out);
  run.force = options.force;
  run.quiet = options.quiet;
  run.threads = options.threads;
  run.dim = dim;
  run.checkpoint_every = options.checkpoint_every;
  run.dry_run = options.dry_run;
  if (options.quiet) spdlog::set_level(spdlog::level::warn);
  return run;
}

// `run --resume DIR`: the scene, dimension and parameters come from the checkpoint.
int resume_command(const CommonOptions& options) {
  if (!options.assignments.empty() || !options.config.empty() || options.dim)
    throw BadInput("--resume takes its scene and parameters from the checkpoint: drop --set, --config and --dim");
  std::string bytes;
  const scenarios::CheckpointHeader header = scenarios::read_checkpoint_header(options.resume, bytes);
  CommonOptions as_scene = options;
  as_scene.scene = header.scene;
  as_scene.dim = header.dim;
  SceneRequest request = resolve_request(as_scene);
  apply_toml(toml::parse(header.params_toml), "checkpoint", request.params);
  const auto run = run_options(options, options.resume, header.dim);
  return scenarios::resume_scene(*request.scene, request.params, run, bytes).exit_code;
}
}  // namespace

int run_command(const CommonOptions& options) {
  if (!options.resume.empty()) return resume_command(options);
  SceneRequest request = resolve_request(options);
  const auto run = run_options(options, options.out.empty() ? "out/" + options.scene : options.out, request.dim);
  return scenarios::run_scene(*request.scene, request.params, run).exit_code;
}

}  // namespace sph::app::cli
