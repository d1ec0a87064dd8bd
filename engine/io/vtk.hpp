#pragma once
// VTK output ParaView opens: one XML PolyData file (.vtp, raw binary appended data) per frame,
// with velocity, pressure, density, tension density, kind and id per particle, and a .pvd
// collection that indexes the frames by simulated time.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/particles.hpp"

namespace sph::engine::io {

template <int D>
std::string vtp_frame(const Particles<D>& particles);

class FrameSeries {
 public:
  explicit FrameSeries(std::filesystem::path folder) : folder_(std::move(folder)) {}
  // Writes frame_NNNNN.vtp and rewrites frames.pvd to include it.
  template <int D>
  void write(const Particles<D>& particles, double time);
  std::size_t count() const { return entries_.size(); }
  // The frames written so far (simulated time, file name), for checkpoints.
  const std::vector<std::pair<double, std::string>>& entries() const { return entries_; }
  void restore(std::vector<std::pair<double, std::string>> entries) { entries_ = std::move(entries); }
  const std::filesystem::path& folder() const { return folder_; }

 private:
  std::filesystem::path folder_;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace sph::engine::io
