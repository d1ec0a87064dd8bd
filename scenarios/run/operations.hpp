#pragma once
// The operations of a run, organised as HOOMD-blue organises one: updaters change the state
// between steps (the wall-viscosity switch), analyzers only read it (the probes), writers write
// files (frames, checkpoints, progress, the summary). Each kind sees the simulation only as it
// may use it: an analyzer or a writer gets it const, so it cannot steer the run.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/io/binary_stream.hpp"
#include "engine/simulation.hpp"

namespace sph::scenarios {

template <int D>
class Updater {
 public:
  virtual ~Updater() = default;
  virtual void update(engine::Simulation<D>& sim) = 0;
  // What it did, into the summary.
  virtual void report(nlohmann::json& summary) const = 0;
  // Its state, for checkpoints.
  virtual void save(engine::io::BinaryWriter& out) const = 0;
  virtual void load(engine::io::BinaryReader& in) = 0;
};

// A measurement taken between steps. It may end the run early (the drop has left the wall), and
// writes its results at the end.
template <int D>
class Analyzer {
 public:
  virtual ~Analyzer() = default;
  virtual void sample(const engine::Simulation<D>& sim) = 0;
  virtual bool finished(const engine::Simulation<D>&) const { return false; }
  virtual void report(const std::filesystem::path& out, nlohmann::json& summary) const = 0;
  // What it has measured so far, for checkpoints.
  virtual void save(engine::io::BinaryWriter& out) const = 0;
  virtual void load(engine::io::BinaryReader& in) = 0;
};

template <int D>
class Writer {
 public:
  virtual ~Writer() = default;
  virtual void write(const engine::Simulation<D>& sim) = 0;
  // Once, when the run has ended (however it ended).
  virtual void finish(const engine::Simulation<D>&) {}
  virtual void save(engine::io::BinaryWriter&) const {}
  virtual void load(engine::io::BinaryReader&) {}
};

}  // namespace sph::scenarios
