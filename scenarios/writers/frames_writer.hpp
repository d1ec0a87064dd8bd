#pragma once
// Writer: VTK frames of the particles (frames/, with a .pvd index; engine/io/vtk.hpp).
#include "engine/io/vtk.hpp"
#include "scenarios/run/operations.hpp"

namespace sph::scenarios {

template <int D>
class FramesWriter final : public Writer<D> {
 public:
  explicit FramesWriter(const std::filesystem::path& out) : frames_(out / "frames") {}
  void write(const engine::Simulation<D>& sim) override { frames_.write<D>(sim.particles(), sim.time()); }
  void save(engine::io::BinaryWriter& out) const override { out.put(frames_.entries()); }
  void load(engine::io::BinaryReader& in) override {
    std::vector<std::pair<double, std::string>> entries;
    in.get(entries);
    frames_.restore(std::move(entries));
  }

 private:
  engine::io::FrameSeries frames_;
};

}  // namespace sph::scenarios
