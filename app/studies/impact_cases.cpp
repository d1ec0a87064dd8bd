#include "impact_cases.hpp"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "engine/io/csv.hpp"

namespace sph::app::studies {

namespace {
// The t_ms and phi columns of a phi.csv, from the first contact on.
void read_phi(const std::filesystem::path& path, ImpactOutcome& outcome) {
  const engine::io::CsvRows table = engine::io::read_csv(path);
  const std::size_t t = table.column("t_ms"), phi = table.column("phi");
  for (const auto& row : table.rows) {
    if (std::stod(row[t]) < 0) continue;
    outcome.t_ms.push_back(std::stod(row[t]));
    outcome.phi.push_back(std::stod(row[phi]));
  }
}
}  // namespace

ImpactOutcome read_impact(const std::filesystem::path& folder, const std::string& name) {
  std::ifstream in(folder / "summary.json");
  const auto s = nlohmann::json::parse(in);
  ImpactOutcome o;
  o.name = name;
  o.nu_wall = s["params"]["nu_wall"].get<double>();
  o.failed = s.contains("failure");
  o.failure = s.value("failure", "");
  o.phi_max = s.value("phi_max", 0.0);
  o.t_phi_max_ms = s["t_phi_max_ms"].is_number() ? s["t_phi_max_ms"].get<double>() : 0.0;
  if (s["contact_time_ms"].is_number()) o.contact_time_ms = s["contact_time_ms"].get<double>();
  o.wall_time_s = s.value("wall_time_s", 0.0);
  read_phi(folder / "phi.csv", o);
  return o;
}

ImpactOutcome run_impact(const StudyOptions& options, const std::string& name, const Overrides& overrides) {
  const ImpactOutcome o = read_impact(run_case(options, "impact", name, overrides).folder, name);
  if (!options.quiet)
    spdlog::info("{}: nu_wall = {:.4g} m^2/s gives phi_max = {:.4f} at {:.2f} ms", name, o.nu_wall, o.phi_max,
                 o.t_phi_max_ms);
  return o;
}

WallViscosityFit fit_wall_viscosity(const StudyOptions& options, double target, double tolerance,
                                    const Overrides& base, const std::string& prefix, int max_runs) {
  WallViscosityFit fit;
  fit.target = target;
  auto evaluate = [&](double log_nu) {
    Overrides o = base;
    o.emplace_back("nu_wall", fmt::format("{:.6g}", std::pow(10.0, log_nu)));
    fit.runs.push_back(run_impact(options, fmt::format("{}run{}", prefix, fit.runs.size()), o));
    if (fit.runs.back().failed) throw std::runtime_error("impact run failed: " + fit.runs.back().failure);
    return fit.runs.back().phi_max - target;  // decreasing in ν'
  };
  auto done = [&](double log_nu, double f) {
    fit.nu_wall = std::pow(10.0, log_nu);
    fit.phi_max = f + target;
    fit.converged = true;
    fit.verdict = fmt::format("nu_wall = {:.4g} m^2/s gives phi_max = {:.4f} (target {:.4f}, within {:.4f})", fit.nu_wall,
                              fit.phi_max, target, tolerance);
    return fit;
  };
  // Bracket: f(lo) > 0 (too little friction: it spreads too far), f(hi) < 0.
  double lo = -4.0, hi = -1.0;
  double f_lo = evaluate(lo);
  if (std::abs(f_lo) <= tolerance) return done(lo, f_lo);
  std::optional<double> known_hi;
  while (f_lo < 0 && lo > -7.0) known_hi = f_lo, hi = lo, lo -= 1.0, f_lo = evaluate(lo);
  if (f_lo < 0) {
    fit.nu_wall = std::pow(10.0, lo), fit.phi_max = f_lo + target;
    fit.verdict = fmt::format("not reachable: even nu_wall = {:.3g} m^2/s spreads only to phi_max = {:.4f} < target {:.4f}",
                              fit.nu_wall, fit.phi_max, target);
    return fit;
  }
  double f_hi = known_hi ? *known_hi : evaluate(hi);
  while (f_hi > 0 && hi < 1.0) lo = hi, f_lo = f_hi, hi += 1.0, f_hi = evaluate(hi);
  if (f_hi > 0) {
    fit.nu_wall = std::pow(10.0, hi), fit.phi_max = f_hi + target;
    fit.verdict = fmt::format("friction saturates: nu_wall = {:.3g} m^2/s still spreads to phi_max = {:.4f} > target {:.4f}",
                              fit.nu_wall, fit.phi_max, target);
    return fit;
  }
  if (std::abs(f_hi) <= tolerance) return done(hi, f_hi);
  // Illinois false position on log10 ν'.
  int side = 0;
  double best = lo, f_best = f_lo;
  while (static_cast<int>(fit.runs.size()) < max_runs) {
    const double u = hi - f_hi * (hi - lo) / (f_hi - f_lo);
    const double f = evaluate(u);
    if (std::abs(f) < std::abs(f_best)) best = u, f_best = f;
    if (std::abs(f) <= tolerance || hi - lo < 0.01) return done(u, f);
    if (f > 0) {  // too much spreading: more friction, the root is above u
      lo = u, f_lo = f;
      if (side == -1) f_hi *= 0.5;
      side = -1;
    } else {
      hi = u, f_hi = f;
      if (side == 1) f_lo *= 0.5;
      side = 1;
    }
  }
  fit.nu_wall = std::pow(10.0, best), fit.phi_max = f_best + target;
  fit.verdict = fmt::format("not converged in {} runs: closest nu_wall = {:.4g} m^2/s gives phi_max = {:.4f} (target {:.4f})",
                            fit.runs.size(), fit.nu_wall, fit.phi_max, target);
  return fit;
}

nlohmann::json outcomes_json(const std::vector<ImpactOutcome>& runs) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& r : runs)
    list.push_back({{"run", r.name}, {"nu_wall", r.nu_wall}, {"phi_max", r.phi_max}, {"t_phi_max_ms", r.t_phi_max_ms},
                    {"wall_time_s", r.wall_time_s}});
  return list;
}

std::vector<ImpactOutcome> outcomes_of(const nlohmann::json& runs) {
  std::vector<ImpactOutcome> list;
  for (const auto& r : runs) {
    ImpactOutcome o;
    o.name = r["run"].get<std::string>();
    o.nu_wall = r["nu_wall"].get<double>(), o.phi_max = r["phi_max"].get<double>();
    o.t_phi_max_ms = r["t_phi_max_ms"].get<double>(), o.wall_time_s = r["wall_time_s"].get<double>();
    list.push_back(std::move(o));
  }
  return list;
}

void write_runs(const std::vector<ImpactOutcome>& runs, const std::filesystem::path& path) {
  engine::io::CsvTable table({"run", "nu_wall_m2_per_s", "phi_max", "t_phi_max_ms", "wall_time_s"});
  for (const auto& r : runs)
    table.add_text_row({r.name, format_number(r.nu_wall), format_number(r.phi_max), format_number(r.t_phi_max_ms),
                        format_number(r.wall_time_s)});
  table.write(path);
}

}  // namespace sph::app::studies
