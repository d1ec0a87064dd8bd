// sphdrop's command line: a thin layer over the engine and the scenes. INTERFACE.md is the
// contract; exit codes: 0 success, 2 bad input, 3 numerical failure, 1 anything else.
#include <CLI/CLI.hpp>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/info.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <iostream>

#include "commands.hpp"
#include "study_commands.hpp"
#include "kernels/simd.hpp"
#include "sphdrop_version.hpp"

using namespace sph;
using namespace sph::app;

int main(int argc, char** argv) {
  spdlog::set_default_logger(spdlog::stderr_color_mt("sphdrop"));
  spdlog::set_pattern("[%H:%M:%S] %^%l%$ %v");

  CLI::App app{"sphdrop: SPH simulation of a water drop hitting a superhydrophobic wall"};
  app.require_subcommand(0, 1);
  app.fallthrough();  // --threads and --log-level may also follow the subcommand
  cli::CommonOptions common;
  app.set_version_flag("--version", std::string("sphdrop ") + sph::version + " (SIMD: " +
                                        sph::kernels::simd_instruction_set() + ", pair batches of " +
                                        std::to_string(sph::kernels::batch_lanes) + ")");
  app.add_option("--log-level", common.log_level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  // The last --threads wins: a Slurm array task appends its CPU count to a planned job line.
  app.add_option("--threads", common.threads, "worker threads (default: all cores)")
      ->check(CLI::Range(1, 1024))
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);

  auto add_scene_options = [&](CLI::App* sub) {
    sub->add_option("--dim", common.dim, "2 or 3 (default: the scene's)")->check(CLI::IsMember({2, 3}));
    sub->add_option("--set", common.assignments, "KEY=VALUE, repeatable (SI units)");
    sub->add_option("--config", common.config, "a TOML file of parameters; --set overrides it");
    sub->add_option("--out", common.out, "output folder (default out/SCENE)");
    sub->add_flag("--quiet", common.quiet, "no progress and no stage table");
    sub->add_flag("--force", common.force, "overwrite an existing output folder");
    sub->add_option("--calibrations", common.calibrations,
                    "the user's calibration folder, read before the shipped tables and written by --write "
                    "(default: $SPHDROP_CALIBRATIONS, else ~/.config/sphdrop/calibrations)");
  };
  auto add_plan_option = [&](CLI::App* sub) {
    sub->add_option("--plan", common.plan,
                    "write the independent units to DIR (jobs.txt, slurm-array.sh) instead of running them");
  };

  auto* scenes = app.add_subcommand("scenes", "list the named scenes");
  auto* params = app.add_subcommand("params", "list every parameter --set accepts: name, unit, range, meaning");
  auto* graph = app.add_subcommand("graph", "print the stage graph a scene would run");
  graph->add_option("scene", common.scene, "scene name")->required();
  add_scene_options(graph);
  auto* run = app.add_subcommand("run", "run one scene and write its outputs");
  auto* scene_name = run->add_option("scene", common.scene, "scene name");
  add_scene_options(run);
  run->add_option("--checkpoint-every", common.checkpoint_every, "write a checkpoint every T simulated seconds")
      ->check(CLI::PositiveNumber);
  auto* resume = run->add_option("--resume", common.resume, "continue the checkpointed run in DIR")->excludes(scene_name);
  run->add_flag("--dry-run", common.dry_run, "print the particles, neighbour entries and memory the run would need; run nothing")
      ->excludes(resume);

  auto* calibrate = app.add_subcommand("calibrate", "calibrate a model coefficient against a target");
  calibrate->require_subcommand(1);
  auto* tension = calibrate->add_subcommand("tension", "find the cohesion k that gives surface tension S");
  double sigma = 0.0;
  bool write_table = false;
  tension->add_option("--sigma", sigma, "target surface tension (N/m)")->required();
  tension->add_flag("--write", write_table, "store the result in the user's tension_calibration.csv (see --calibrations)");
  add_scene_options(tension);
  add_plan_option(tension);

  auto* wall_viscosity = calibrate->add_subcommand("wall-viscosity", "find the wall viscosity that gives phi_max = X");
  double target_phi = 0.0;
  wall_viscosity->add_option("--target-phi", target_phi, "target maximum spreading ratio")->required();
  wall_viscosity->add_flag("--write", write_table, "store the result in the user's wall_viscosity_calibration.csv (see --calibrations)");
  add_scene_options(wall_viscosity);
  add_plan_option(wall_viscosity);

  auto* sweep = app.add_subcommand("sweep", "a parameter sweep");
  sweep->require_subcommand(1);
  auto* table1 = sweep->add_subcommand("table1", "the paper's Table 1: five impacts, one a Weber number");
  add_scene_options(table1);
  add_plan_option(table1);

  auto* study = app.add_subcommand("study", "a multi-run study");
  std::string study_name;
  study->add_option("name", study_name, "wall-viscosity, convergence, stability or adhesion")
      ->required()
      ->check(CLI::IsMember({"wall-viscosity", "convergence", "stability", "adhesion"}));
  add_scene_options(study);
  add_plan_option(study);

  auto* collect = app.add_subcommand("collect", "the tables and plots of a --plan folder whose units have run");
  std::string plan_folder;
  collect->add_option("folder", plan_folder, "a folder written by --plan DIR")->required();
  // One unit of a plan: the lines of DIR/jobs.txt call it (the unit's parameters are in
  // DIR/plan.json, written once by --plan, so the line stays short and the planned unit runs the
  // very function the direct command runs). Hidden: it is not for typing.
  auto* unit = app.add_subcommand("unit", "")->group("");
  std::string unit_name;
  unit->add_option("folder", plan_folder, "a folder written by --plan DIR")->required();
  unit->add_option("name", unit_name, "the unit's name in DIR/plan.json")->required();
  unit->add_flag("--quiet", common.quiet, "no progress");

  auto* plot = app.add_subcommand("plot", "turn an output folder into PNGs (plot_run.py of the data folder)");
  std::string plot_folder;
  plot->add_option("folder", plot_folder, "an output folder of sphdrop run")->required();

  try {
    app.parse(argc, argv);
    if (run->parsed() && common.scene.empty() && common.resume.empty())
      throw CLI::ValidationError("run", "a scene name or --resume DIR is required");
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  spdlog::set_level(spdlog::level::from_str(common.log_level));
  common.threads_given = common.threads > 0;
  const int threads = common.threads > 0 ? common.threads : tbb::info::default_concurrency();
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  common.threads = threads;

  if (app.got_subcommand(scenes)) return cli::guarded([&] { return cli::list_scenes(std::cout); });
  if (app.got_subcommand(params)) return cli::guarded([&] { return cli::list_parameters(std::cout); });
  if (app.got_subcommand(graph)) return cli::guarded([&] { return cli::print_graph(common, std::cout); });
  if (app.got_subcommand(run)) return cli::guarded([&] { return cli::run_command(common); });
  if (wall_viscosity->parsed())
    return cli::guarded([&] {
      return cli::study_command(common, "calibrate-wall-viscosity", "calibrate-wall-viscosity",
                                {{"target_phi", target_phi}, {"write", write_table}});
    });
  if (tension->parsed())
    return cli::guarded([&] {
      return cli::study_command(common, "calibrate-tension", "calibrate-tension", {{"sigma", sigma}, {"write", write_table}});
    });
  if (table1->parsed()) return cli::guarded([&] { return cli::study_command(common, "table1", "table1", nlohmann::json::object()); });
  if (study->parsed())
    return cli::guarded([&] {
      nlohmann::json arguments = nlohmann::json::object();
      if (study_name == "convergence") {
        arguments["dims"] = common.dim ? std::vector<int>{common.dim} : std::vector<int>{2, 3};
        for (const auto& assignment : common.assignments)  // --set kernel=K: that kernel alone
          if (assignment.starts_with("kernel=")) arguments["kernels"] = std::vector<std::string>{assignment.substr(7)};
      }
      return cli::study_command(common, study_name, study_name, arguments);
    });
  if (collect->parsed()) return cli::guarded([&] { return cli::collect_command(plan_folder); });
  if (unit->parsed()) return cli::guarded([&] { return cli::unit_command(common, plan_folder, unit_name); });
  if (plot->parsed()) return cli::guarded([&] { return cli::plot_command(plot_folder); });
  std::cout << app.help();
  return 0;
}
