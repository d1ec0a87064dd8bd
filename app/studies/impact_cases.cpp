#include "impact_cases.hpp"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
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

namespace {
// The range of log10 ν' (m²/s) searched, and where the search starts: 1e-4, the low end of the old
// bracket [1e-4, 1e-1] that held the paper's ν' (0.007–0.048).
constexpr double log_nu_lowest = -7.0, log_nu_highest = 1.0, log_nu_start = -4.0;
// The maximum counts as located when its bracket is narrower than this (decades).
constexpr double narrowest_top = 0.1;

struct OutOfRuns {};
struct Answer {
  double log_nu, phi;
};

// The parabola through three points a < b < c: its value at x, and its vertex where it is concave.
struct Parabola {
  double a, fa, slope, curvature;  // p(x) = fa + slope (x − a) + curvature (x − a)(x − b)
  double b;
  double at(double x) const { return fa + slope * (x - a) + curvature * (x - a) * (x - b); }
  bool concave() const { return curvature < 0; }
  double vertex() const { return 0.5 * (a + b) - slope / (2 * curvature); }
};
Parabola parabola(double a, double fa, double b, double fb, double c, double fc) {
  const double ab = (fb - fa) / (b - a), bc = (fc - fb) / (c - b);
  return {a, fa, ab, (bc - ab) / (c - a), b};
}
}  // namespace

// Why the maximum first: φ_max(ν') was assumed monotone decreasing (more friction, less spreading),
// but docs/impact-and-table1.md measured it otherwise at We 20–27.5 with h/dx = 2: below about
// 1e-4 m²/s less friction spreads the drop *less* (We 27.5: 1.608, 1.589, 1.577, 1.571 at
// ν' = 1e-4 … 1e-7, and 1.567 at 1e-3), so walking down by decades from 1e-4 missed a maximum that
// lies between two decades, and a bracket could hold a root on the low-ν' branch. The root taken
// is the one on the high-ν' side of the maximum: that branch is the physical one, where more wall
// friction spreads less; the low branch is particle-scale noise of a nearly frictionless wall.
// The search assumes one maximum (φ_max rises, then falls) and so, with points x1 < x2 evaluated,
// φ(x1) > φ(x2) places x2 past the maximum, and φ(lo) > target > φ(hi) with lo < hi brackets the
// high-side root.
WallViscosityFit search_wall_viscosity(const std::function<double(double log_nu)>& phi_max_at, double target,
                                       double tolerance, int max_runs) {
  WallViscosityFit fit;
  fit.target = target;
  std::map<double, double> seen;  // log10 ν' → φ_max, every evaluation, never one point twice
  auto cached = [&](double x) {
    const auto it = seen.lower_bound(x - 1e-9);
    return it != seen.end() && it->first <= x + 1e-9 ? it : seen.end();
  };
  // A point within tolerance is the answer only where it is known not to lie on the low branch:
  // past the maximum (a point of less friction spreads further), or the maximum itself, with
  // lower points on both sides.
  auto answer = [&]() -> std::optional<Answer> {
    std::optional<Answer> best;
    const auto top = std::max_element(seen.begin(), seen.end(), [](auto& l, auto& r) { return l.second < r.second; });
    double largest_left = -std::numeric_limits<double>::infinity();
    for (auto it = seen.begin(); it != seen.end(); ++it) {
      const auto [x, phi] = *it;
      const bool past_top = largest_left > phi;
      const bool bracketed_top = it == top && it != seen.begin() && std::next(it) != seen.end();
      if (std::abs(phi - target) <= tolerance && (past_top || bracketed_top) &&
          (!best || std::abs(phi - target) < std::abs(best->phi - target)))
        best = Answer{x, phi};
      largest_left = std::max(largest_left, phi);
    }
    return best;
  };
  auto phi = [&](double x) {
    if (const auto it = cached(x); it != seen.end()) return it->second;
    if (static_cast<int>(seen.size()) >= max_runs) throw OutOfRuns{};
    const double value = phi_max_at(x);
    seen.emplace(x, value);
    if (const auto a = answer()) throw *a;
    return value;
  };
  auto largest = [&] {
    const auto it = std::max_element(seen.begin(), seen.end(), [](auto& l, auto& r) { return l.second < r.second; });
    return Answer{it->first, it->second};
  };
  auto reaches = [&] { return std::any_of(seen.begin(), seen.end(), [&](auto& p) { return p.second > target; }); };
  auto done = [&](double log_nu, double phi_max) {
    fit.nu_wall = std::pow(10.0, log_nu);
    fit.phi_max = phi_max;
    fit.converged = true;
    fit.verdict = fmt::format("nu_wall = {:.4g} m^2/s gives phi_max = {:.4f} (target {:.4f}, within {:.4f})", fit.nu_wall,
                              fit.phi_max, target, tolerance);
    return fit;
  };
  auto unreachable = [&] {
    const Answer top = largest();
    fit.nu_wall = std::pow(10.0, top.log_nu), fit.phi_max = top.phi;
    fit.verdict = fmt::format(
        "not reachable: the largest phi_max over nu_wall in [1e-7, 10] m^2/s is {:.4f} at nu_wall = {:.3g} m^2/s < target {:.4f}",
        fit.phi_max, fit.nu_wall, target);
    return fit;
  };
  double high_side_from = log_nu_highest;  // where the high-side root search began, for the verdict
  try {
    // 1. The maximum, or a point that spreads further than the target. Decades from 1e-4 in the
    // direction φ_max rises, until it falls again (a bracket a < b < c around the maximum) or a
    // point passes the target.
    std::optional<std::array<double, 3>> top;
    auto walk = [&](double x, double step) {  // φ(x − step) ≤ φ(x) is known
      while (phi(x) <= target) {
        const double next = x + step;
        if (next < log_nu_lowest - 1e-9 || next > log_nu_highest + 1e-9) return;  // the maximum at an end
        if (phi(next) <= phi(x)) {
          top = std::array<double, 3>{std::min(x - step, next), x, std::max(x - step, next)};
          return;
        }
        x = next;
      }
    };
    if (phi(log_nu_start) <= target) {
      if (phi(log_nu_start - 1) > phi(log_nu_start))
        walk(log_nu_start - 1, -1.0);
      else
        walk(log_nu_start, 1.0);
      if (!reaches() && !top) return unreachable();
    }
    // Refine the maximum only until a point passes the target, or a parabola through the bracket
    // that predicted the last point within tolerance peaks below target − tolerance, or the
    // bracket is narrower than `narrowest_top`.
    if (top && !reaches()) {
      auto [a, b, c] = *top;
      while (c - a >= narrowest_top) {
        const Parabola p = parabola(a, phi(a), b, phi(b), c, phi(c));
        const double margin = 0.05 * (c - a);
        double x = b + (c - b > b - a ? 0.381966 * (c - b) : -0.381966 * (b - a));  // golden section
        if (p.concave() && p.vertex() > a + margin && p.vertex() < c - margin) {
          double v = p.vertex();
          if (std::abs(v - b) < margin) v = b + (v >= b ? margin : -margin);
          if (v > a && v < c && cached(v) == seen.end()) x = v;
        }
        if (cached(x) != seen.end()) break;  // nothing left to learn at this resolution
        const double value = phi(x);
        if (value > target) break;
        const bool confirmed = p.concave() && std::abs(value - p.at(x)) <= tolerance;
        const double peak = p.concave() ? p.at(p.vertex()) : std::max({phi(a), phi(b), phi(c)});
        if (value > phi(b))
          (x < b ? c : a) = b, b = x;
        else
          (x < b ? a : c) = x;
        if (confirmed && peak < target - tolerance) return unreachable();
      }
      if (!reaches()) return unreachable();
    }
    // 2. The root on the high-ν' side: between the last point past the target and the first
    // point to its right, found by decades upwards where none is known yet.
    double lo = std::prev(std::find_if(seen.rbegin(), seen.rend(), [&](auto& p) { return p.second > target; }).base())->first;
    high_side_from = lo;
    double hi;
    if (const auto right = seen.upper_bound(lo + 1e-9); right != seen.end()) {
      hi = right->first;
    } else {
      hi = lo < -1.0 ? -1.0 : std::min(lo + 1.0, log_nu_highest);
      while (lo < log_nu_highest && phi(hi) > target) lo = hi, hi = std::min(hi + 1.0, log_nu_highest);
      if (phi(lo) > target && lo >= log_nu_highest - 1e-9) {
        fit.nu_wall = std::pow(10.0, lo), fit.phi_max = phi(lo);
        fit.verdict = fmt::format(
            "friction saturates: nu_wall = {:.3g} m^2/s still spreads to phi_max = {:.4f} > target {:.4f}", fit.nu_wall,
            fit.phi_max, target);
        return fit;
      }
    }
    // Illinois false position on log10 ν'. While φ(lo) is within tolerance of the target without
    // being known past the maximum, false position would creep along lo: bisect instead.
    double f_lo = phi(lo) - target, f_hi = phi(hi) - target;
    int side = 0;
    while (true) {
      double u = phi(lo) - target > tolerance ? hi - f_hi * (hi - lo) / (f_hi - f_lo) : 0.5 * (lo + hi);
      if (cached(u) != seen.end()) u = 0.5 * (lo + hi);
      const double f = phi(u) - target;
      if (hi - lo < 0.01) return done(u, f + target);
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
  } catch (const Answer& a) {
    return done(a.log_nu, a.phi);
  } catch (const OutOfRuns&) {
    if (!reaches()) {
      const Answer top = largest();
      fit.nu_wall = std::pow(10.0, top.log_nu), fit.phi_max = top.phi;
      fit.verdict = fmt::format(
          "not converged in {} runs: the largest phi_max found, {:.4f} at nu_wall = {:.4g} m^2/s, is below the target "
          "{:.4f}, and the maximum is not located",
          seen.size(), fit.phi_max, fit.nu_wall, target);
      return fit;
    }
    std::optional<Answer> closest;  // on the high side only
    for (const auto& [x, v] : seen)
      if (x >= high_side_from - 1e-9 && (!closest || std::abs(v - target) < std::abs(closest->phi - target)))
        closest = Answer{x, v};
    fit.nu_wall = std::pow(10.0, closest->log_nu), fit.phi_max = closest->phi;
    fit.verdict = fmt::format(
        "not converged in {} runs: closest nu_wall = {:.4g} m^2/s gives phi_max = {:.4f} (target {:.4f})", seen.size(),
        fit.nu_wall, fit.phi_max, target);
    return fit;
  }
}

WallViscosityFit fit_wall_viscosity(const StudyOptions& options, double target, double tolerance,
                                    const Overrides& base, const std::string& prefix, int max_runs) {
  std::vector<ImpactOutcome> runs;
  auto phi_max_at = [&](double log_nu) {
    Overrides o = base;
    o.emplace_back("nu_wall", fmt::format("{:.6g}", std::pow(10.0, log_nu)));
    runs.push_back(run_impact(options, fmt::format("{}run{}", prefix, runs.size()), o));
    if (runs.back().failed) throw std::runtime_error("impact run failed: " + runs.back().failure);
    return runs.back().phi_max;
  };
  WallViscosityFit fit = search_wall_viscosity(phi_max_at, target, tolerance, max_runs);
  fit.runs = std::move(runs);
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
