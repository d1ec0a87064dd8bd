#pragma once
// Runs one scene: builds it, steps the simulation to t_end (or a fixed number of steps), samples
// the probes, writes frames, and writes the INTERFACE.md outputs (summary.json, stages.json,
// params.toml and each probe's files) into the output folder.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "scene.hpp"

namespace sph::scenarios {

struct RunOptions {
  std::filesystem::path out;  // output folder
  bool force = false;         // overwrite an existing output folder
  bool quiet = false;         // no progress or stage table on the console
  int threads = 0;            // recorded in the summary (the caller sets the thread limit)
  int dim = 3;
};

struct RunResult {
  int exit_code = 0;  // 0 success, 3 numerical failure
  nlohmann::json summary;
};

// Throws BadInput (before anything is written) for an existing folder without `force` or for
// parameters the scene rejects.
RunResult run_scene(const Scene& scene, ParamSet& params, const RunOptions& options);

// Checks the output folder can be used (exists → needs force); creates nothing.
void check_output_folder(const std::filesystem::path& out, bool force);
// Creates (or, with force, empties) the output folder.
void prepare_output_folder(const std::filesystem::path& out, bool force);

// The parameters as JSON values (numbers, strings, booleans), and as TOML.
nlohmann::json params_json(const ParamSet& params);
std::string params_toml(const ParamSet& params);

}  // namespace sph::scenarios
