#include "stability.hpp"

#include <spdlog/fmt/fmt.h>

#include <cmath>
#include <fstream>
#include <map>
#include <optional>

#include "engine/io/atomic_file.hpp"
#include "engine/io/csv.hpp"

namespace sph::app::studies {

namespace {
struct Case {
  std::string name, scene;
  int dim;
  Overrides overrides;
  std::string policy;  // the time-step policy, as the table states it
  // Why the case is meant to fail, or empty where it is meant to run stably: the table sets each
  // outcome against it.
  std::string meant_to_fail = {};
};

std::vector<Case> cases() {
  const Overrides impact2d{{"dx", "0.08e-3"}, {"frame_every", "0"}, {"t_end", "4e-3"}};
  auto with = [](Overrides base, const Overrides& extra) {
    base.insert(base.end(), extra.begin(), extra.end());
    return base;
  };
  const Overrides oscillation{{"dx", "0.08e-3"}, {"nu", "0"}, {"t_end", "22e-3"}};
  std::vector<Case> c{
      {"wall viscosity 1e-2, implicit drag", "impact", 2, with(impact2d, {{"nu_wall", "1e-2"}}), "adaptive, implicit drag"},
      {"wall viscosity 1e-2, explicit drag", "impact", 2, with(impact2d, {{"nu_wall", "1e-2"}, {"wall_drag", "explicit"}, {"t_end", "1e-3"}}), "adaptive incl. 0.125 h^2/nu', explicit drag"},
      {"wall viscosity 1e-1, implicit drag", "impact", 2, with(impact2d, {{"nu_wall", "1e-1"}}), "adaptive, implicit drag"},
      {"wall viscosity 1e-1, explicit drag", "impact", 2, with(impact2d, {{"nu_wall", "1e-1"}, {"wall_drag", "explicit"}, {"t_end", "0.5e-3"}}), "adaptive incl. 0.125 h^2/nu', explicit drag"},
      {"wall viscosity 1e-1, explicit drag at the acoustic step", "impact", 2, with(impact2d, {{"nu_wall", "1e-1"}, {"wall_drag", "explicit"}, {"dt", "2e-6"}}), "fixed 2e-6 s, explicit drag"},
      {"sound speed 20 m/s", "impact", 2, with(impact2d, {{"c0", "20"}}), "adaptive"},
      {"sound speed 50 m/s", "impact", 2, with(impact2d, {{"c0", "50"}}), "adaptive"},
      {"sound speed 100 m/s", "impact", 2, with(impact2d, {{"c0", "100"}}), "adaptive"},
      {"cohesion 10x the calibrated k", "impact", 2, with(impact2d, {{"k", "0.0157"}}), "adaptive"},
      {"h/dx = 1.0", "impact", 2, with(impact2d, {{"h_over_dx", "1.0"}}), "adaptive"},
      {"h/dx = 1.5", "impact", 2, with(impact2d, {{"h_over_dx", "1.5"}}), "adaptive"},
      {"h/dx = 2.0", "impact", 2, with(impact2d, {{"h_over_dx", "2.0"}}), "adaptive"},
      {"We 300 (v0 = 3.1 m/s)", "impact", 2, with(impact2d, {{"v0", "3.1"}, {"t_end", "3e-3"}}), "adaptive"},
      {"We 1200 (v0 = 6.2 m/s)", "impact", 2, with(impact2d, {{"v0", "6.2"}, {"t_end", "2e-3"}}), "adaptive"},
      {"We 300, 3D", "impact", 3, {{"dx", "0.2e-3"}, {"v0", "3.1"}, {"t_end", "3e-3"}, {"frame_every", "0"}}, "adaptive"},
      {"oblique impact, 45 degrees", "impact", 2, with(impact2d, {{"angle", "45"}, {"t_end", "6e-3"}}), "adaptive"},
      {"oblique impact, 45 degrees, 3D", "impact", 3, {{"dx", "0.2e-3"}, {"angle", "45"}, {"t_end", "6e-3"}, {"frame_every", "0"}}, "adaptive"},
      {"drop resting on the wall for 1 s", "drop-on-wall", 2, {{"dx", "0.1e-3"}, {"t_end", "1"}, {"sample_every", "5e-3"}}, "adaptive"},
      {"very coarse: d0/dx = 10", "impact", 2, {{"dx", "0.218e-3"}, {"frame_every", "0"}, {"t_end", "16e-3"}}, "adaptive"},
      {"very fine: dx = 0.01 mm", "impact", 2, {{"dx", "0.01e-3"}, {"frame_every", "0"}, {"t_end", "0.3e-3"}}, "adaptive"},
  };
  // The kernel claim on the scenes themselves: clumping of a drop at rest (10 ms) and of the impact.
  const Overrides still{{"dx", "0.08e-3"}, {"t_end", "10e-3"}, {"frame_every", "0"}};
  for (const char* kernel : {"quintic-mod", "cubic"}) {
    const std::string why = kernel == std::string("cubic") ? "the kernel claim's other side: the cubic B-spline pairs" : "";
    c.push_back({fmt::format("drop at rest, {} pressure kernel", kernel), "still-drop", 2, with(still, {{"kernel", kernel}}), "adaptive", why});
    c.push_back({fmt::format("impact, {} pressure kernel", kernel), "impact", 2, with(impact2d, {{"kernel", kernel}}), "adaptive", why});
  }
  // Verlet integrates δ-SPH's diffusion inside its leapfrogged density rate, which is unstable
  // above cfl 0.1 (docs/stability.md); kick-drift-kick applies it once a step.
  for (const char* integrator : {"kdk", "verlet"})
    for (const char* cfl : {"0.1", "0.2", "0.4"}) {
      const std::string why = integrator == std::string("verlet") && cfl != std::string("0.1")
                                  ? "Verlet with delta-SPH past its limit (cfl 0.1)"
                                  : "";
      c.push_back({fmt::format("undamped oscillating drop, {}, cfl {}", integrator, cfl), "oscillation", 2,
                   with(oscillation, {{"integrator", integrator}, {"cfl", cfl}}), fmt::format("adaptive, cfl {}", cfl), why});
      c.push_back({fmt::format("impact, {}, cfl {}", integrator, cfl), "impact", 2,
                   with(impact2d, {{"integrator", integrator}, {"cfl", cfl}}), fmt::format("adaptive, cfl {}", cfl), why});
    }
  return c;
}

std::string most_frequent_limit(const nlohmann::json& limits) {
  std::string best = "-";
  long most = -1;
  for (const auto& [name, count] : limits.items())
    if (count.get<long>() > most) most = count.get<long>(), best = name;
  return best;
}

// Energy drift relative to the largest kinetic energy: from energy.csv (total energy) or, for
// impacts, phi.csv (the dissipated column is what the total has lost, so a gain is negative loss).
std::optional<double> energy_drift(const nlohmann::json& s) {
  if (s.contains("energy")) return s["energy"]["drift_over_max_kinetic"].get<double>();
  if (s.contains("impact") && s["impact"].contains("energy_J")) {
    const auto& e = s["impact"]["energy_J"];
    return -e["final_dissipated"].get<double>() / e["initial_kinetic"].get<double>();
  }
  return std::nullopt;
}

}  // namespace

std::string stability_outcome(const nlohmann::json& s) {
  if (s.contains("failure")) return "unstable: " + s["failure"].get<std::string>();
  const auto& f = s["final_state"];
  if (f["clumped_fraction"].get<double>() > 0.01)
    return "unstable: particles clumped (over 1% have a neighbour closer than dx/2)";
  if (f["max_density_error"].get<double>() > 0.1) return "unstable: density error above 10%";
  // Free drops and impacts alike: an impact can only lose energy.
  if (energy_drift(s).value_or(0.0) > 1.0) return "unstable: energy grew by more than the largest kinetic energy";
  return "stable";
}

namespace {
// One unit a case; a run that fails numerically is an outcome the table states, not a failed unit.
class Stability final : public Study {
 public:
  std::string name() const override { return "stability"; }
  bool failed(const nlohmann::json&) const override { return false; }

  std::vector<Unit> units(const StudyOptions&) const override {
    std::vector<Unit> units;
    for (const auto& c : cases())
      units.push_back(run_unit_spec(fmt::format("case{:02d}", units.size()), c.scene, c.dim, c.overrides,
                                    {{"case", c.name}, {"policy", c.policy}, {"meant_to_fail", c.meant_to_fail}}));
    return units;
  }

  int collect(const StudyOptions& options, const std::vector<UnitResult>& results) const override {
    engine::io::CsvTable table({"case", "scene", "dim", "parameters", "time_step_policy", "steps", "limiting_criterion",
                                "max_density_error", "energy_drift", "min_pair_distance_over_dx", "clumped_fraction",
                                "phi_max", "outcome", "meant_to_fail", "as_meant"});
    nlohmann::json rows = nlohmann::json::array();
    int not_as_meant = 0;
    for (const auto& [unit, folder, s] : results) {
      const std::string name = unit.spec["case"].get<std::string>(), scene = unit.spec["scene"].get<std::string>();
      const Overrides overrides = overrides_of(unit.spec);
      std::map<std::string, std::string> last;  // a later override wins, as in the run
      for (const auto& [k, v] : overrides) last[k] = v;
      std::string parameters;
      for (const auto& [k, v] : overrides)
        if (last.count(k) && k != "frame_every") parameters += (parameters.empty() ? "" : " ") + k + "=" + last[k], last.erase(k);
      const auto& f = s["final_state"];
      const std::string result = stability_outcome(s);
      const std::optional<double> drift = energy_drift(s);
      const std::string why = unit.spec["meant_to_fail"].get<std::string>();
      const bool as_meant = (result == "stable") == why.empty();
      not_as_meant += as_meant ? 0 : 1;
      table.add_text_row({name, scene, std::to_string(unit.spec["dim"].get<int>()), parameters,
                          unit.spec["policy"].get<std::string>(), std::to_string(s["steps"].get<long>()),
                          most_frequent_limit(s["dt_limited_by"]), format_number(f["max_density_error"].get<double>()),
                          drift ? format_number(*drift) : "-",
                          f["min_pair_distance_over_dx"].is_number() ? format_number(f["min_pair_distance_over_dx"].get<double>()) : "-",
                          format_number(f["clumped_fraction"].get<double>()),
                          s.contains("phi_max") && s["phi_max"].is_number() ? format_number(s["phi_max"].get<double>()) : "-",
                          result, why.empty() ? "-" : why, as_meant ? "yes" : "no"});
      rows.push_back({{"case", name}, {"outcome", result}, {"meant_to_fail", why}, {"as_meant", as_meant},
                      {"steps", s["steps"]}, {"wall_time_s", s["wall_time_s"]}});
      fmt::print("{:<60} {}{}\n", name, result, as_meant ? "" : "  (NOT as meant)");
    }
    table.write(options.out / "stability.csv");
    engine::io::write_atomically(options.out / "summary.json", nlohmann::json{{"cases", rows}, {"not_as_meant", not_as_meant}}.dump(2) + "\n");
    return 0;
  }
};
}  // namespace

const Study& stability_study() {
  static const Stability study;
  return study;
}

}  // namespace sph::app::studies
