#include "plan_files.hpp"

#include <spdlog/fmt/fmt.h>

#include <fstream>

#include "engine/io/atomic_file.hpp"
#include "scenarios/parameters.hpp"
#include "sphdrop_version.hpp"

namespace sph::app::studies {

namespace fs = std::filesystem;

namespace {
constexpr int plan_format = 1;

// One word for the shell, whatever the path holds.
std::string shell_quote(const std::string& word) {
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string job_line(const Plan& plan, const fs::path& binary, const Unit& unit) {
  std::string line = fmt::format("{} unit {} {}", shell_quote(binary.string()), shell_quote(plan.options.out.string()),
                                 shell_quote(unit.name));
  if (plan.threads_per_unit > 0) line += fmt::format(" --threads {}", plan.threads_per_unit);
  return line;
}

// One array task a line of jobs.txt. `--threads` appended last wins over one in the line (the
// option takes the last value given), so the task uses the CPUs Slurm gave it.
std::string slurm_script(const Plan& plan) {
  const std::string dir = plan.options.out.string();
  return fmt::format(
      "#!/bin/bash\n"
      "# sphdrop {study}: {n} independent units, one a Slurm array task (line SLURM_ARRAY_TASK_ID of\n"
      "# jobs.txt). Submit: sbatch {dir}/slurm-array.sh (sbatch -c N for N threads a unit); a unit\n"
      "# already finished is skipped, so a failed array can be submitted again as it is. Then:\n"
      "# sphdrop collect {dir}\n"
      "#SBATCH --job-name=sphdrop-{study}\n"
      "#SBATCH --array=1-{n}\n"
      "#SBATCH --cpus-per-task={cpus}\n"
      "#SBATCH --output={dir}/slurm-%A_%a.out\n"
      "set -euo pipefail\n"
      "line=$(sed -n \"${{SLURM_ARRAY_TASK_ID}}p\" {quoted_dir}/jobs.txt)\n"
      "[[ -n $line ]] || {{ echo \"no line $SLURM_ARRAY_TASK_ID in {dir}/jobs.txt\" >&2; exit 2; }}\n"
      "eval \"$line --threads ${{SLURM_CPUS_PER_TASK:-1}}\"\n",
      fmt::arg("study", plan.study), fmt::arg("n", plan.units.size()), fmt::arg("dir", dir),
      fmt::arg("quoted_dir", shell_quote(dir)), fmt::arg("cpus", std::max(plan.threads_per_unit, 1)));
}
}  // namespace

fs::path this_binary() { return fs::read_symlink("/proc/self/exe"); }

void write_plan(const Plan& plan, const fs::path& binary) {
  nlohmann::json units = nlohmann::json::array();
  std::string jobs;
  for (const auto& unit : plan.units) {
    units.push_back({{"name", unit.name}, {"folder", (plan.options.out / unit.name).string()}, {"spec", unit.spec}});
    jobs += job_line(plan, binary, unit) + "\n";
  }
  const nlohmann::json json = {
      {"sphdrop_plan", plan_format},
      {"sphdrop_version", sph::version},
      {"study", plan.study},
      {"options", {{"dim", plan.options.dim}, {"common", overrides_json(plan.options.common)},
                   {"arguments", plan.options.arguments}, {"threads_per_unit", plan.threads_per_unit},
                   {"calibrations", plan.options.calibrations.string()}}},
      {"units", units}};
  const fs::path& dir = plan.options.out;
  engine::io::write_atomically(dir / "jobs.txt", jobs);
  engine::io::write_atomically(dir / "slurm-array.sh", slurm_script(plan));
  fs::permissions(dir / "slurm-array.sh", fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
  engine::io::write_atomically(dir / "plan.json", json.dump(2) + "\n");  // last: a folder with it is a whole plan
}

Plan read_plan(const fs::path& dir) {
  const fs::path path = dir / "plan.json";
  std::ifstream in(path);
  if (!in) throw scenarios::BadInput(fmt::format("{}: no plan.json there (not a folder written by --plan DIR)", dir.string()));
  Plan plan;
  try {
    const auto json = nlohmann::json::parse(in);
    if (json.at("sphdrop_plan").get<int>() != plan_format) throw std::runtime_error("another plan format");
    plan.study = json.at("study").get<std::string>();
    const auto& o = json.at("options");
    plan.options.out = fs::absolute(dir).lexically_normal();
    plan.options.dim = o.at("dim").get<int>();
    plan.options.common = overrides_of({{"overrides", o.at("common")}});
    plan.options.arguments = o.at("arguments");
    plan.threads_per_unit = o.at("threads_per_unit").get<int>();
    plan.options.calibrations = o.value("calibrations", std::string());
    for (const auto& u : json.at("units")) plan.units.push_back({u.at("name").get<std::string>(), u.at("spec")});
  } catch (const std::exception& e) {
    throw scenarios::BadInput(fmt::format("{}: not a sphdrop plan of this version ({})", path.string(), e.what()));
  }
  if (!find_study(plan.study))
    throw scenarios::BadInput(fmt::format("{}: unknown study '{}'", path.string(), plan.study));
  return plan;
}

}  // namespace sph::app::studies
