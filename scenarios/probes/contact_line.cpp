#include "contact_line.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace sph::scenarios {

template <int D>
ContactLine contact_line(const engine::Particles<D>& p, const ContactGeometry<D>& g, double below) {
  ContactLine line;
  // The particles' lateral offsets from the impact axis, and their centre.
  const auto lateral = [&](std::size_t i) {
    engine::Vec<D> offset = p.position[i] - g.axis;
    offset[D - 1] = 0.0;
    return offset;
  };
  const auto counted = [&](std::size_t i) {
    return p.kind[i] == engine::Kind::Fluid && p.position[i][D - 1] - g.wall_surface < below;
  };
  engine::Vec<D> sum = engine::Vec<D>::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!counted(i)) continue;
    line.lowest_height = std::min(line.lowest_height, p.position[i][D - 1] - g.wall_surface);
    sum += lateral(i);
    ++line.count;
  }
  if (line.count == 0) return line;
  const engine::Vec<D> centre = sum / static_cast<double>(line.count);
  constexpr int sectors = D == 2 ? 2 : 16;
  std::array<double, sectors> reach{};
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!counted(i)) continue;
    const engine::Vec<D> r = lateral(i) - centre;
    int sector;
    if constexpr (D == 2) sector = r[0] < 0 ? 0 : 1;
    else sector = std::min(sectors - 1, static_cast<int>((std::atan2(r[1], r[0]) + M_PI) / (2 * M_PI) * sectors));
    reach[sector] = std::max(reach[sector], r.norm());
  }
  double mean_reach = 0.0;
  for (double r : reach) mean_reach += r / sectors;
  line.phi = (2.0 * mean_reach + g.dx) / g.d0;
  line.phi_extent = (2.0 * *std::max_element(reach.begin(), reach.end()) + g.dx) / g.d0;
  return line;
}

template ContactLine contact_line<2>(const engine::Particles<2>&, const ContactGeometry<2>&, double);
template ContactLine contact_line<3>(const engine::Particles<3>&, const ContactGeometry<3>&, double);

}  // namespace sph::scenarios
