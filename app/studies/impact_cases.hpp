#pragma once
// Impact runs as the studies use them: one run's φ_max, its time and φ(t); and the bracketed
// root search for the wall viscosity ν' that gives a target φ_max.
#include <optional>
#include <string>
#include <vector>

#include "study_runner.hpp"

namespace sph::app::studies {

struct ImpactOutcome {
  std::string name;
  double nu_wall = 0.0;          // m²/s, while spreading
  double phi_max = 0.0;
  double t_phi_max_ms = 0.0;
  std::optional<double> contact_time_ms;
  double wall_time_s = 0.0;
  std::vector<double> t_ms, phi;  // φ(t), t from the first contact
  bool failed = false;
  std::string failure;
};

ImpactOutcome run_impact(const StudyOptions& options, const std::string& name, const Overrides& overrides);
// The outcome of a finished impact run, from its folder (summary.json and phi.csv).
ImpactOutcome read_impact(const std::filesystem::path& folder, const std::string& name);

struct WallViscosityFit {
  double target = 0.0;
  double nu_wall = 0.0;   // the ν' found (or the bracket end nearest the target)
  double phi_max = 0.0;   // what it gives
  bool converged = false;
  std::string verdict;    // one line: converged, or why not, with the numbers
  std::vector<ImpactOutcome> runs;
};

// Finds ν' with |φ_max(ν') − target| ≤ tolerance by false position (Illinois) on log10 ν', over a
// bracket [1e-4, 1e-1] m²/s widened by decades (down to 1e-7, up to 10) until it holds the target.
// φ_max(ν') is monotone decreasing: more friction, less spreading. `base` applies to every run.
WallViscosityFit fit_wall_viscosity(const StudyOptions& options, double target, double tolerance,
                                    const Overrides& base, const std::string& prefix, int max_runs = 9);

// Writes the runs of a fit as a CSV: name, nu_wall, phi_max, t_phi_max_ms, wall_time_s.
void write_runs(const std::vector<ImpactOutcome>& runs, const std::filesystem::path& path);
// Those columns as JSON (a unit's summary carries them), and back.
nlohmann::json outcomes_json(const std::vector<ImpactOutcome>& runs);
std::vector<ImpactOutcome> outcomes_of(const nlohmann::json& runs);

}  // namespace sph::app::studies
