#include "vtk.hpp"

#include <spdlog/fmt/fmt.h>

#include <cstdint>
#include <cstring>

#include "atomic_file.hpp"

namespace sph::engine::io {

namespace {
// Appended raw data: each array is a UInt64 byte count followed by its bytes (little endian,
// as on every machine sphdrop targets; the header says so).
class Appended {
 public:
  template <class T>
  std::size_t add(const std::vector<T>& values) {
    const std::size_t offset = bytes_.size();
    const std::uint64_t n = values.size() * sizeof(T);
    append(&n, sizeof n);
    append(values.data(), n);
    return offset;
  }
  const std::string& bytes() const { return bytes_; }

 private:
  void append(const void* data, std::size_t n) { bytes_.append(static_cast<const char*>(data), n); }
  std::string bytes_;
};

std::string data_array(const char* type, const char* name, int components, std::size_t offset) {
  return fmt::format("        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" "
                     "format=\"appended\" offset=\"{}\"/>\n", type, name, components, offset);
}

template <int D>
std::vector<double> as_3d(const std::vector<Vec<D>>& v) {
  std::vector<double> out(3 * v.size(), 0.0);
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int d = 0; d < D; ++d) out[3 * i + d] = v[i][d];
  return out;
}
}  // namespace

template <int D>
std::string vtp_frame(const Particles<D>& p) {
  const std::size_t n = p.size();
  Appended data;
  std::string point_data;
  point_data += data_array("Float64", "velocity", 3, data.add(as_3d<D>(p.velocity)));
  point_data += data_array("Float64", "pressure", 1, data.add(p.pressure));
  point_data += data_array("Float64", "density", 1, data.add(p.density));
  point_data += data_array("Float64", "tension_density", 1, data.add(p.tension_density));
  std::vector<std::uint8_t> kind(n);
  for (std::size_t i = 0; i < n; ++i) kind[i] = static_cast<std::uint8_t>(p.kind[i]);
  point_data += data_array("UInt8", "kind", 1, data.add(kind));
  point_data += data_array("UInt32", "id", 1, data.add(p.id));
  const std::string points = data_array("Float64", "Points", 3, data.add(as_3d<D>(p.position)));
  std::vector<std::int64_t> connectivity(n), offsets(n);
  for (std::size_t i = 0; i < n; ++i) connectivity[i] = static_cast<std::int64_t>(i), offsets[i] = static_cast<std::int64_t>(i + 1);
  std::string verts = data_array("Int64", "connectivity", 1, data.add(connectivity));
  verts += data_array("Int64", "offsets", 1, data.add(offsets));

  std::string xml = fmt::format(
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      "  <PolyData>\n"
      "    <Piece NumberOfPoints=\"{0}\" NumberOfVerts=\"{0}\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
      "      <PointData Scalars=\"density\" Vectors=\"velocity\">\n{1}      </PointData>\n"
      "      <Points>\n{2}      </Points>\n"
      "      <Verts>\n{3}      </Verts>\n"
      "    </Piece>\n"
      "  </PolyData>\n"
      "  <AppendedData encoding=\"raw\">\n   _",
      n, point_data, points, verts);
  xml += data.bytes();
  xml += "\n  </AppendedData>\n</VTKFile>\n";
  return xml;
}

template <int D>
void FrameSeries::write(const Particles<D>& particles, double time) {
  std::filesystem::create_directories(folder_);
  const std::string name = fmt::format("frame_{:05d}.vtp", entries_.size());
  write_atomically(folder_ / name, vtp_frame<D>(particles));
  entries_.emplace_back(time, name);
  std::string pvd =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (const auto& [t, file] : entries_)
    pvd += fmt::format("    <DataSet timestep=\"{:.9g}\" group=\"\" part=\"0\" file=\"{}\"/>\n", t, file);
  pvd += "  </Collection>\n</VTKFile>\n";
  write_atomically(folder_ / "frames.pvd", pvd);
}

template std::string vtp_frame<2>(const Particles<2>&);
template std::string vtp_frame<3>(const Particles<3>&);
template void FrameSeries::write<2>(const Particles<2>&, double);
template void FrameSeries::write<3>(const Particles<3>&, double);

}  // namespace sph::engine::io
