#include "wall_calibration.hpp"

#include <cmath>
#include <algorithm>
#include <string>
#include <vector>

#include "calibrations.hpp"

namespace sph::scenarios {

namespace {
bool same(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); }
}  // namespace

std::optional<WallCalibration> wall_calibration(const WallCalibrationKey& key) {
  // dim,kernel,h_over_dx,dx,d0,v0,target_phi,nu_wall,phi_max,phi_max_paper_nu,date
  const std::vector<std::string> columns{"dim", "kernel", "h_over_dx", "dx", "d0", "v0",
                                         "target_phi", "nu_wall", "phi_max", "phi_max_paper_nu"};
  for (const auto& c : calibration_rows("wall_viscosity_calibration.csv", columns)) {
    const auto kernel = kernels::parse_kernel(c[1]);
    if (kernel && std::stoi(c[0]) == key.dim && *kernel == key.kernel && same(std::stod(c[2]), key.h_over_dx) &&
        same(std::stod(c[3]), key.dx) && same(std::stod(c[4]), key.d0) && same(std::stod(c[5]), key.v0))
      return WallCalibration{std::stod(c[7]), std::stod(c[8]), std::stod(c[9]), std::stod(c[6])};
  }
  return std::nullopt;
}

}  // namespace sph::scenarios
