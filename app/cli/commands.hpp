#pragma once
// The commands behind the CLI's subcommands.
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "scenarios/parameters.hpp"
#include "app/studies/study_runner.hpp"
#include "scenarios/scene.hpp"

namespace sph::app::cli {

struct CommonOptions {
  std::string log_level = "info";
  int threads = 0;
  int dim = 0;  // 0: the scene's default
  std::vector<std::string> assignments;
  std::string config;
  std::string out;
  std::string scene;
  bool quiet = false;
  bool force = false;
  double checkpoint_every = 0.0;
  bool dry_run = false;        // run --dry-run: the memory estimate only
  std::string resume;
  std::string calibrations;    // --calibrations DIR: the user's calibration folder (scenarios/calibrations.hpp)
  std::string plan;            // --plan DIR of the multi-run commands
  bool threads_given = false;  // --threads was on the command line
};

// Runs a command, mapping errors to exit codes: BadInput → 2 (one line on stderr), anything
// else → 1.
int guarded(const std::function<int()>& command);

int list_scenes(std::ostream& out);
int list_parameters(std::ostream& out);
int print_graph(const CommonOptions& options, std::ostream& out);
int run_command(const CommonOptions& options);
// Runs plot_run.py (app/plots/, from the data folder) on an output folder; its exit code.
int plot_command(const std::string& folder);

// The scene, its dimension and its parameters from --dim, --config and --set.
struct SceneRequest {
  const scenarios::Scene* scene;
  int dim;
  scenarios::ParamSet params;
};
SceneRequest resolve_request(const CommonOptions& options);

// Study options from the common ones: the folder (default out/NAME), the dimension (default: the
// scene's), the user's --set and --config as overrides for every case.
studies::StudyOptions study_options(const CommonOptions& options, const std::string& name, const std::string& scene);

}  // namespace sph::app::cli
