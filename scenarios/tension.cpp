#include "tension.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "tension_table.hpp"

namespace sph::scenarios {

double continuum_coefficient(int dim) { return dim == 2 ? 5.0 / (7.0 * std::numbers::pi) : 31.0 / 140.0; }

double continuum_k(int dim, double sigma, double rho0, double tension_h) {
  return sigma / (continuum_coefficient(dim) * rho0 * rho0 * tension_h);
}

double continuum_sigma(int dim, double k, double rho0, double tension_h) {
  return continuum_coefficient(dim) * k * rho0 * rho0 * tension_h;
}

namespace {
struct Row {
  CalibrationKey key;
  double ratio;
};

std::vector<Row> parse_table() {
  std::vector<Row> rows;
  std::istringstream in{std::string(tension_calibration_csv)};
  std::string line;
  std::getline(in, line);  // header: dim,kernel,h_over_dx,tension_h_factor,k_ratio,...
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::istringstream cellstream(line);
    for (std::string cell; std::getline(cellstream, cell, ',');) cells.push_back(cell);
    if (cells.size() < 5) continue;
    const auto kernel = kernels::parse_kernel(cells[1]);
    if (!kernel) continue;
    rows.push_back({{std::stoi(cells[0]), *kernel, std::stod(cells[2]), std::stod(cells[3])}, std::stod(cells[4])});
  }
  return rows;
}
}  // namespace

std::optional<double> calibration_ratio(const CalibrationKey& key) {
  static const std::vector<Row> rows = parse_table();
  for (const auto& r : rows)
    if (r.key.dim == key.dim && r.key.kernel == key.kernel &&
        std::abs(r.key.h_over_dx - key.h_over_dx) < 1e-9 &&
        std::abs(r.key.tension_h_factor - key.tension_h_factor) < 1e-9)
      return r.ratio;
  return std::nullopt;
}

double k_for_sigma(const CalibrationKey& key, double sigma, double rho0, double tension_h) {
  const auto ratio = calibration_ratio(key);
  if (!ratio)
    spdlog::warn("no tension calibration for {}D, kernel {}, h/dx {}, h~/h {}: using the continuum k "
                 "(run `sphdrop calibrate tension`)", key.dim, kernels::to_string(key.kernel),
                 key.h_over_dx, key.tension_h_factor);
  return ratio.value_or(1.0) * continuum_k(key.dim, sigma, rho0, tension_h);
}

double sigma_for_k(const CalibrationKey& key, double k, double rho0, double tension_h) {
  return continuum_sigma(key.dim, k, rho0, tension_h) / calibration_ratio(key).value_or(1.0);
}

}  // namespace sph::scenarios
