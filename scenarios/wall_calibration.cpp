#include "wall_calibration.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "wall_table.hpp"

namespace sph::scenarios {

namespace {
struct Row {
  WallCalibrationKey key;
  WallCalibration value;
};

bool same(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); }

std::vector<Row> parse() {
  std::vector<Row> rows;
  std::istringstream in{std::string(wall_viscosity_calibration_csv)};
  std::string line;
  std::getline(in, line);  // dim,kernel,h_over_dx,dx,d0,v0,target_phi,nu_wall,phi_max,phi_max_paper_nu,date
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) c.push_back(cell);
    const auto kernel = c.size() >= 10 ? kernels::parse_kernel(c[1]) : std::nullopt;
    if (!kernel) continue;
    rows.push_back({{std::stoi(c[0]), *kernel, std::stod(c[2]), std::stod(c[3]), std::stod(c[4]), std::stod(c[5])},
                    {std::stod(c[7]), std::stod(c[8]), std::stod(c[9]), std::stod(c[6])}});
  }
  return rows;
}
}  // namespace

std::optional<WallCalibration> wall_calibration(const WallCalibrationKey& key) {
  static const std::vector<Row> rows = parse();
  for (const auto& r : rows)
    if (r.key.dim == key.dim && r.key.kernel == key.kernel && same(r.key.h_over_dx, key.h_over_dx) &&
        same(r.key.dx, key.dx) && same(r.key.d0, key.d0) && same(r.key.v0, key.v0))
      return r.value;
  return std::nullopt;
}

}  // namespace sph::scenarios
