#pragma once
// Impact runs as the studies use them: one run's φ_max, its time and φ(t); and the bracketed
// search for the wall viscosity ν' that gives a target φ_max.
#include <functional>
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

// Finds ν' with |φ_max(ν') − target| ≤ tolerance on the branch where more friction spreads less,
// over log10 ν' ∈ [−7, 1] (search_wall_viscosity below, with each evaluation an impact run);
// `base` applies to every run, and max_runs bounds their number.
WallViscosityFit fit_wall_viscosity(const StudyOptions& options, double target, double tolerance,
                                    const Overrides& base, const std::string& prefix, int max_runs = 9);

// The search of fit_wall_viscosity over any φ_max(log10 ν'), which it calls at most max_runs times
// and never twice at one point. φ_max(ν') is not monotone at We 20–27.5 (docs/impact-and-table1.md):
// it rises with ν' up to about 1e-4 m²/s, then falls. So the search first looks for the maximum
// (decades from 1e-4, then parabolic or golden-section steps only until a point reaches the target
// or the maximum is pinned below it) and says "not reachable" with the largest φ_max found when the
// target lies above it; otherwise it takes the root on the high-ν' side of the maximum by Illinois
// false position, and says "friction saturates" when even ν' = 10 m²/s spreads too far. Returns
// everything but `runs`, which stays empty (the caller's φ_max_at keeps its own).
WallViscosityFit search_wall_viscosity(const std::function<double(double log_nu)>& phi_max_at, double target,
                                       double tolerance, int max_runs = 9);

// Writes the runs of a fit as a CSV: name, nu_wall, phi_max, t_phi_max_ms, wall_time_s.
void write_runs(const std::vector<ImpactOutcome>& runs, const std::filesystem::path& path);
// Those columns as JSON (a unit's summary carries them), and back.
nlohmann::json outcomes_json(const std::vector<ImpactOutcome>& runs);
std::vector<ImpactOutcome> outcomes_of(const nlohmann::json& runs);

}  // namespace sph::app::studies
