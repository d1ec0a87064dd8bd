#include "study_runner.hpp"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <ctime>

#include "app/plot_script.hpp"
#include "scenarios/runner.hpp"

namespace sph::app::studies {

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
  if (app::run_plot_script(script, args, /*quiet=*/true) != 0) spdlog::warn("plot {} was not made (needs python3-matplotlib)", script);
}

std::string format_number(double value) { return fmt::format("{:.6g}", value); }

std::string today() {
  const std::time_t now = std::time(nullptr);
  char text[16];
  std::strftime(text, sizeof text, "%Y-%m-%d", std::gmtime(&now));
  return text;
}

}  // namespace sph::app::studies
