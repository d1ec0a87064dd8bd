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
  double checkpoint_every = 0.0;  // s of simulated time between checkpoints (0 = none)
  bool dry_run = false;           // print the memory estimate and run nothing
};

struct RunResult {
  int exit_code = 0;  // 0 success, 3 numerical failure
  nlohmann::json summary;
};

// Throws BadInput (before anything is written) for an existing folder without `force`, for
// parameters the scene rejects, or for a run whose memory estimate (engine/memory_estimate.hpp,
// from the scene laid out without its relaxation) exceeds the memory available; with dry_run,
// prints that estimate and runs nothing.
RunResult run_scene(const Scene& scene, ParamSet& params, const RunOptions& options);

// A checkpoint (OUT/checkpoint.bin, written every checkpoint_every and on SIGINT) starts with the
// scene, its dimension and its parameters, so a run continues from its folder alone.
struct CheckpointHeader {
  std::string scene;
  int dim = 0;
  std::string params_toml;
};
CheckpointHeader read_checkpoint_header(const std::filesystem::path& folder, std::string& bytes);
// Continues a run from `checkpoint` (the bytes read_checkpoint_header returned), writing into the
// same folder; it ends with the same state, bit for bit, as the run would have uninterrupted.
RunResult resume_scene(const Scene& scene, ParamSet& params, const RunOptions& options, const std::string& checkpoint);

// The parameters that build a scene's particles and model without relaxing its drop (no
// simulation runs): for the memory estimate, a resumed run and the stage graph.
ParamSet without_relaxation(const ParamSet& params);

// Checks the output folder can be used (exists → needs force); creates nothing.
void check_output_folder(const std::filesystem::path& out, bool force);
// Creates (or, with force, empties) the output folder.
void prepare_output_folder(const std::filesystem::path& out, bool force);

// The parameters as JSON values (numbers, strings, booleans), and as TOML.
nlohmann::json params_json(const ParamSet& params);
std::string params_toml(const ParamSet& params);

}  // namespace sph::scenarios
