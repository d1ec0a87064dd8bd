#pragma once
// The checkpoint format (OUT/checkpoint.bin): the scene, its dimension and its parameters, so a
// run continues from its folder alone; then the wall time so far, the simulation's whole state,
// every operation's trigger and state (scenarios/run/schedule.hpp) and the stage times.
#include <filesystem>
#include <string>

#include "schedule.hpp"
#include "scenarios/parameters.hpp"

namespace sph::scenarios {

struct CheckpointHeader {
  std::string scene;
  int dim = 0;
  std::string params_toml;
};

// Reads FOLDER/checkpoint.bin into `bytes` and returns its header; BadInput if there is none or
// it is not a checkpoint of this version.
CheckpointHeader read_checkpoint_header(const std::filesystem::path& folder, std::string& bytes);

template <int D>
void write_checkpoint(const std::filesystem::path& out, const ParamSet& params, const engine::Simulation<D>& sim,
                      const Schedule<D>& schedule, double wall_time);

// Restores the simulation and the operations from a checkpoint's bytes; returns the wall time its
// earlier parts took.
template <int D>
double read_checkpoint(const std::string& bytes, engine::Simulation<D>& sim, Schedule<D>& schedule);

}  // namespace sph::scenarios
