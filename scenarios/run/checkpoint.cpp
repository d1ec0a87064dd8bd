#include "checkpoint.hpp"

#include <spdlog/fmt/fmt.h>

#include <fstream>

#include "engine/io/atomic_file.hpp"
#include "params_file.hpp"

namespace sph::scenarios {

namespace {
// Raised whenever the saved state changes meaning: 5 holds the cluster list in every cohesion
// scene and a neighbour list without the cohesion's segment where no stage reads it.
constexpr const char* checkpoint_magic = "sphdrop-checkpoint-6";

CheckpointHeader read_header(engine::io::BinaryReader& r) {
  CheckpointHeader h;
  std::string magic;
  r.get(magic);
  if (magic != checkpoint_magic) throw std::runtime_error("not a checkpoint");
  r.get(h.scene), r.get(h.dim), r.get(h.params_toml);
  return h;
}
}  // namespace

CheckpointHeader read_checkpoint_header(const std::filesystem::path& folder, std::string& bytes) {
  std::ifstream in(folder / "checkpoint.bin", std::ios::binary);
  if (!in) throw BadInput(fmt::format("--resume {}: no checkpoint.bin there", folder.string()));
  bytes.assign(std::istreambuf_iterator<char>(in), {});
  engine::io::BinaryReader r(bytes);
  try {
    return read_header(r);
  } catch (const std::exception&) {
    throw BadInput(fmt::format("--resume {}: checkpoint.bin is not a sphdrop checkpoint of this version", folder.string()));
  }
}

template <int D>
void write_checkpoint(const std::filesystem::path& out, const ParamSet& params, const engine::Simulation<D>& sim,
                      const Schedule<D>& schedule, double wall_time) {
  engine::io::BinaryWriter w;
  w.put(std::string(checkpoint_magic));
  w.put(params.scene());
  w.put(static_cast<int>(D));
  w.put(params_toml(params));
  w.put(wall_time);
  sim.save(w);
  schedule.save(w);
  std::vector<double> seconds;
  std::vector<std::size_t> calls;
  for (const auto& t : sim.graph().times()) seconds.push_back(t.seconds), calls.push_back(t.calls);
  w.put(seconds), w.put(calls);
  engine::io::write_atomically(out / "checkpoint.bin", w.bytes());
}

template <int D>
double read_checkpoint(const std::string& bytes, engine::Simulation<D>& sim, Schedule<D>& schedule) {
  engine::io::BinaryReader r(bytes);
  read_header(r);
  double wall_time = 0.0;
  r.get(wall_time);
  sim.load(r);
  schedule.load(r);
  std::vector<double> seconds;
  std::vector<std::size_t> calls;
  r.get(seconds), r.get(calls);
  sim.graph().restore_times(seconds, calls);
  if (!r.at_end()) throw std::runtime_error("checkpoint has unexpected trailing data");
  return wall_time;
}

template void write_checkpoint<2>(const std::filesystem::path&, const ParamSet&, const engine::Simulation<2>&,
                                  const Schedule<2>&, double);
template void write_checkpoint<3>(const std::filesystem::path&, const ParamSet&, const engine::Simulation<3>&,
                                  const Schedule<3>&, double);
template double read_checkpoint<2>(const std::string&, engine::Simulation<2>&, Schedule<2>&);
template double read_checkpoint<3>(const std::string&, engine::Simulation<3>&, Schedule<3>&);

}  // namespace sph::scenarios
