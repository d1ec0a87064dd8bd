#pragma once
// Runs one scene: builds it, relaxes its drops, puts its operations and the run's writers on a
// schedule (scenarios/run/schedule.hpp), and runs the loop (scenarios/run/run_loop.hpp); the
// writers write the INTERFACE.md outputs (summary.json, stages.json, params.toml, frames,
// checkpoints and each probe's files) into the output folder.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "run/checkpoint.hpp"
#include "run/output_folder.hpp"
#include "run/params_file.hpp"
#include "scene.hpp"

namespace sph::scenarios {

struct RunOptions {
  std::filesystem::path out;  // output folder
  bool force = false;         // overwrite an existing output folder
  bool quiet = false;         // no progress or stage table on the console
  int threads = 0;            // recorded in the summary (the caller sets the thread limit)
  int dim = 3;
  double checkpoint_every = 0.0;  // s of simulated time between checkpoints (0 = none)
  bool dry_run = false;           // print the memory estimate and run nothing
};

struct RunResult {
  int exit_code = 0;  // 0 success, 1 interrupted, 3 numerical failure
  nlohmann::json summary;
};

// Throws BadInput (before anything is written) for an existing folder without `force`, for
// parameters the scene rejects, or for a run whose memory estimate (engine/memory_estimate.hpp,
// from the scene as built, before its relaxation) exceeds the memory available; with dry_run,
// prints that estimate and runs nothing.
RunResult run_scene(const Scene& scene, ParamSet& params, const RunOptions& options);

// Continues a run from `checkpoint` (the bytes read_checkpoint_header returned), writing into the
// same folder; it ends with the same state, bit for bit, as the run would have uninterrupted.
RunResult resume_scene(const Scene& scene, ParamSet& params, const RunOptions& options, const std::string& checkpoint);

}  // namespace sph::scenarios
