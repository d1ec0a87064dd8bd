#include "unit_runner.hpp"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <fstream>

#include "engine/io/atomic_file.hpp"
#include "plan_files.hpp"
#include "scenarios/calibrations.hpp"
#include "scenarios/runner.hpp"

namespace sph::app::studies {

namespace fs = std::filesystem;

namespace {
nlohmann::json read_summary(const fs::path& folder) {
  std::ifstream in(folder / "summary.json");
  return nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
}

// Runs one unit into options.out / unit.name unless it is finished; its summary.
nlohmann::json run_unit(const Study& study, const StudyOptions& options, const Unit& unit) {
  const fs::path folder = options.out / unit.name;
  if (unit_finished(folder)) {
    if (!options.quiet) spdlog::info("unit {}: finished before, skipped", unit.name);
    return read_summary(folder);
  }
  fs::remove_all(folder);  // half-written: redone from the start
  fs::create_directories(folder);
  try {
    study.run(options, unit);
  } catch (const scenarios::BadInput&) {
    throw;
  } catch (const std::exception& e) {
    // A unit that cannot finish records why, so that collect names it (and a rerun skips it).
    engine::io::write_atomically(folder / "summary.json",
                                 nlohmann::json{{"unit", unit.name}, {"failure", e.what()}}.dump(2) + "\n");
    spdlog::error("unit {}: {}", unit.name, e.what());
  }
  return read_summary(folder);
}

// A planned unit and its collect read (and --write writes) the calibrations the plan was made with.
void use_calibrations(const Plan& plan) {
  if (!plan.options.calibrations.empty()) scenarios::set_user_calibrations(plan.options.calibrations);
}

Plan make_plan(const Study& study, const StudyOptions& options, int threads_per_unit) {
  check_overrides(options, study.scene());
  Plan plan{study.name(), options, study.units(options), threads_per_unit};
  plan.options.out = fs::absolute(options.out).lexically_normal();
  return plan;
}

// The study's tables from its units' folders; every unit must be finished and not failed.
int collect(const Study& study, const Plan& plan) {
  std::vector<UnitResult> results;
  std::vector<std::string> missing, failed;
  for (const auto& unit : plan.units) {
    const fs::path folder = plan.options.out / unit.name;
    if (!unit_finished(folder)) {
      missing.push_back(unit.name);
      continue;
    }
    nlohmann::json summary = read_summary(folder);
    if (study.failed(summary)) failed.push_back(fmt::format("{} ({})", unit.name, summary.value("failure", "")));
    results.push_back({unit, folder, std::move(summary)});
  }
  if (!missing.empty() || !failed.empty()) {
    std::string message = fmt::format("collect {}: of {} units", plan.options.out.string(), plan.units.size());
    if (!missing.empty()) message += fmt::format(", {} not finished: {}", missing.size(), fmt::join(missing, " "));
    if (!failed.empty()) message += fmt::format(", {} failed: {}", failed.size(), fmt::join(failed, "; "));
    throw scenarios::BadInput(message + "; nothing written");
  }
  return study.collect(plan.options, results);
}
}  // namespace

bool unit_finished(const fs::path& folder) {
  if (!fs::is_regular_file(folder / "summary.json")) return false;
  const nlohmann::json summary = read_summary(folder);
  return summary.is_object() && !summary.contains("interrupted");
}

int run_study(const Study& study, const StudyOptions& options) {
  const Plan plan = make_plan(study, options, 0);
  scenarios::check_output_folder(plan.options.out, options.force);
  scenarios::prepare_output_folder(plan.options.out, options.force);
  write_plan(plan, this_binary());
  for (const auto& unit : plan.units) {
    const nlohmann::json summary = run_unit(study, plan.options, unit);
    if (study.failed(summary))
      throw std::runtime_error(fmt::format("unit {} failed: {}", unit.name, summary.value("failure", "")));
  }
  return collect(study, plan);
}

int plan_study(const Study& study, const StudyOptions& options, int threads_per_unit) {
  const Plan plan = make_plan(study, options, threads_per_unit);
  const fs::path& dir = plan.options.out;
  if (fs::exists(dir) && !(fs::is_directory(dir) && fs::is_empty(dir)) && !options.force)
    throw scenarios::BadInput(fmt::format("--plan {}: the folder exists and is not empty: choose another or pass --force "
                                          "to overwrite it", dir.string()));
  scenarios::prepare_output_folder(dir, options.force);
  write_plan(plan, this_binary());
  fmt::print("{} units of {} planned in {}:\n  parallel -j N < {}/jobs.txt    or    sbatch {}/slurm-array.sh\n"
             "  then: sphdrop collect {}\n", plan.units.size(), plan.study, dir.string(), dir.string(), dir.string(),
             dir.string());
  return 0;
}

int run_plan_unit(const fs::path& dir, const std::string& name, const StudyOptions& options) {
  Plan plan = read_plan(dir);
  use_calibrations(plan);
  const Study& study = *find_study(plan.study);
  plan.options.threads = options.threads;
  plan.options.quiet = options.quiet;
  for (const auto& unit : plan.units)
    if (unit.name == name) return study.failed(run_unit(study, plan.options, unit)) ? 1 : 0;
  throw scenarios::BadInput(fmt::format("unit: the plan in {} has no unit '{}'", dir.string(), name));
}

int collect_plan(const fs::path& dir) {
  const Plan plan = read_plan(dir);
  use_calibrations(plan);
  return collect(*find_study(plan.study), plan);
}

}  // namespace sph::app::studies
