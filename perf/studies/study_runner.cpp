#include "study_runner.hpp"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <cstdlib>
#include <ctime>
#include <fstream>

#include "engine/io/atomic_file.hpp"

#include "scenarios/runner.hpp"

#ifndef SPHDROP_SOURCE_DIR
#define SPHDROP_SOURCE_DIR "."
#endif

namespace sph::studies {

namespace {
scenarios::ParamSet case_params(const StudyOptions& options, const std::string& scene_name,
                                const Overrides& overrides, const scenarios::Scene*& scene) {
  scene = scenarios::find_scene(scene_name);
  if (!scene) throw std::logic_error("study uses unknown scene " + scene_name);
  scenarios::ParamSet params = scene->parameters(options.dim);
  for (const auto& [k, v] : options.common) params.set(k, v);
  for (const auto& [k, v] : overrides) params.set(k, v);
  return params;
}
}  // namespace

void check_overrides(const StudyOptions& options, const std::string& scene) {
  const scenarios::Scene* s = nullptr;
  case_params(options, scene, {}, s);
}

CaseResult run_case(const StudyOptions& options, const std::string& scene_name, const std::string& name,
                    const Overrides& overrides) {
  const scenarios::Scene* scene = nullptr;
  scenarios::ParamSet params = case_params(options, scene_name, overrides, scene);
  scenarios::RunOptions run;
  run.out = options.out / name;
  run.force = true;  // the study owns its folder
  run.quiet = true;
  run.threads = options.threads;
  run.dim = options.dim;
  if (!options.quiet) spdlog::info("case {}: running {}", name, scene_name);
  const scenarios::RunResult result = scenarios::run_scene(*scene, params, run);
  if (!options.quiet)
    spdlog::info("case {}: {} steps in {:.1f} s{}", name, result.summary.value("steps", 0),
                 result.summary.value("wall_time_s", 0.0), result.exit_code ? " (failed)" : "");
  return {result.exit_code, result.summary, run.out};
}

void make_plot(const std::string& script, const std::vector<std::string>& args) {
  std::string command = fmt::format("/usr/bin/python3 '{}/perf/plots/{}'", SPHDROP_SOURCE_DIR, script);
  for (const auto& a : args) command += " '" + a + "'";
  command += " > /dev/null 2>&1";
  if (std::system(command.c_str()) != 0) spdlog::warn("plot {} was not made (needs python3-matplotlib)", script);
}

std::string format_number(double value) { return fmt::format("{:.6g}", value); }

std::string today() {
  const std::time_t now = std::time(nullptr);
  char text[16];
  std::strftime(text, sizeof text, "%Y-%m-%d", std::gmtime(&now));
  return text;
}

void replace_table_row(const std::filesystem::path& path, const std::string& key, const std::string& row) {
  std::ifstream in(path);
  std::string kept, line;
  bool header = true;
  while (std::getline(in, line)) {
    if (!header && line.rfind(key, 0) == 0) continue;
    kept += line + "\n";
    header = false;
  }
  engine::io::write_atomically(path, kept + row + "\n");
}

}  // namespace sph::studies
