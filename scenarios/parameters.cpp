#include "parameters.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

namespace sph::scenarios {

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();

std::vector<ParamSpec> make_registry() {
  using T = ParamType;
  return {
      {"d0", T::Real, "m", "drop diameter", 0, 0.1, true},
      {"v0", T::Real, "m/s", "impact speed", 0, 50},
      {"angle", T::Real, "degree", "impact angle from the wall normal (0 = head-on)", 0, 80},
      {"dx", T::Real, "m", "initial particle spacing", 0, 1.0, true},
      {"h_over_dx", T::Real, "", "smoothing length over dx", 1.0, 3.0},
      {"rho0", T::Real, "kg/m^3", "reference density", 1, 1e5},
      {"nu", T::Real, "m^2/s", "fluid kinematic viscosity", 0, 10},
      {"nu_wall", T::Real, "m^2/s", "wall viscosity while the drop spreads (auto: calibrated, else the paper's)", 0, 10,
       false, true},
      {"nu_wall_recoil", T::Real, "m^2/s", "wall viscosity once the contact line recedes", 0, 10},
      {"sigma", T::Real, "N/m", "surface tension (k is derived from it)", 0, 10},
      {"k", T::Real, "m^5/(kg s^2)", "cohesion coefficient, overrides sigma", 0, 1e6, false, true},
      {"c0", T::Real, "m/s", "numerical sound speed", 0, 1e4, true, true},
      {"gamma", T::Real, "", "Tait exponent", 1, 15},
      {"gravity", T::Real, "m/s^2", "gravitational acceleration (magnitude)", 0, 1e4},
      {"viscosity", T::Choice, "", "viscosity model: Morris laminar with nu, or Monaghan artificial with alpha", 0, 0,
       false, false, {"laminar", "artificial"}},
      {"alpha", T::Real, "", "Monaghan artificial viscosity coefficient", 0, 10},
      {"column_width", T::Real, "m", "dam break: width a of the water column", 0, 100, true},
      {"column_height", T::Real, "m", "dam break: height of the water column", 0, 100, true},
      {"tank_length", T::Real, "m", "dam break: length of the tank", 0, 1000, true},
      {"tank_height", T::Real, "m", "dam break: height of the tank walls", 0, 1000, true},
      {"adhesion", T::Real, "", "wall adhesion strength, as a fraction of k (0 = off)", 0, 10},
      {"kernel", T::Choice, "", "pressure kernel", 0, 0, false, false,
       {"quintic-mod", "cubic", "wendland-c2", "quintic-spline"}},
      {"tension_h_factor", T::Real, "", "cohesion smoothing length over h", 1.0, 3.0},
      {"cohesion_form", T::Choice, "", "cohesion through p~/rho~^2 = -k, or through rho~", 0, 0,
       false, false, {"cancelled", "general"}},
      {"tension_diagnostics", T::Flag, "", "compute rho~ even where the force does not need it"},
      {"tait_tension", T::Choice, "", "where the Tait tension (p < 0) acts between fluid particles: the pressure "
       "kernel (eq. 6), nowhere (clipped), the cohesion kernel W~, or the pressure difference p_j - p_i away "
       "from free surfaces (Sun et al. 2018's tensile instability control; unstable in fast impacts)", 0, 0, false, false,
       {"pressure-kernel", "clip", "tension-kernel", "difference"}},
      {"delta_sph", T::Real, "", "delta-SPH density diffusion coefficient (0 = none; 0.1 is usual)", 0, 1},
      {"delta_sph_form", T::Choice, "", "the density differences delta-SPH leaves alone: any linear field, through "
       "renormalised gradients (Antuono 2010), or the hydrostatic one only (Fourtakas 2019)", 0, 0, false, false,
       {"antuono", "fourtakas"}},
      {"delta_sph_memory", T::Real, "h/c0", "delta-SPH diffuses rho minus its running mean over this time, leaving a "
       "liquid at rest alone (0 = rho itself; Antuono form only)", 0, 1e4},
      {"artificial_stress", T::Real, "", "Monaghan's artificial stress epsilon where p < 0 (0 = none; 0.2 is usual)",
       0, 1},
      {"shifting", T::Real, "", "particle shifting coefficient A, shift = -A h |v| dt grad C (0 = none; 2 is usual ungated)",
       0, 20},
      {"shifting_gate", T::Real, "dx", "shift only particles with a fluid partner closer than this (0 = all)", 0, 2},
      {"cfl", T::Real, "", "acoustic Courant number", 0, 1, true},
      {"t_end", T::Real, "s", "simulated time", 0, 1e3, true},
      {"steps", T::Integer, "", "run this many steps instead of t_end (0 = use t_end)", 0, 1e9},
      {"dt", T::Real, "s", "fixed time step (0 = adaptive)", 0, 1},
      {"dt_floor", T::Real, "", "stop when dt falls below this fraction of the initial acoustic step", 0, 1},
      {"frame_every", T::Real, "s", "interval between VTK frames (0 = none)", 0, 1e3},
      {"run_until", T::Choice, "", "end an impact at t_end, shortly after phi_max, or after lift-off", 0, 0,
       false, false, {"t_end", "phi_max", "liftoff"}},
      {"sample_every", T::Real, "s", "interval between measurements", 0, 1e3, true},
      {"wall_drag", T::Choice, "", "wall friction integration", 0, 0, false, false, {"implicit", "explicit"}},
      {"wall_friction", T::Choice, "", "the wall viscosity drags the whole velocity (eq. 3), or its tangential part only",
       0, 0, false, false, {"full", "tangential"}},
      {"wall_alpha", T::Real, "", "Monaghan artificial viscosity against the wall particles only (0 = none)", 0, 10},
      {"wall_boundary", T::Choice, "", "wall pressure: the wall's own continuity density (dynamic boundary condition), "
       "or extrapolated from the fluid (Adami et al. 2012)", 0, 0, false, false, {"dynamic", "extrapolated"}},
      {"integrator", T::Choice, "", "time integrator", 0, 0, false, false, {"verlet", "kdk"}},
      {"skin", T::Real, "dx", "neighbour-list skin, in units of dx (0 = rebuild every step)", 0, 4},
      {"search", T::Choice, "", "neighbour search", 0, 0, false, false, {"cell-list", "kd-tree"}},
      {"escape", T::Choice, "", "a particle leaving the domain stops the run or is removed", 0, 0,
       false, false, {"stop", "remove"}},
      {"wall_layers", T::Integer, "", "layers of wall particles (auto: as deep as the kernel support)", 1, 10, false, true},
      {"amplitude", T::Real, "", "initial deformation (mode 2), as a fraction of the radius", 0, 0.5},
      {"jitter", T::Real, "dx", "random displacement of lattice particles, in units of dx", 0, 0.5},
      {"strain", T::Real, "", "initial uniform compression (<0) or stretch (>0) of the lattice", -0.5, 0.5},
      {"layout", T::Choice, "", "initial particle layout of a drop", 0, 0, false, false, {"shells", "lattice"}},
      {"relax_time", T::Real, "s", "damped relaxation of the drop before the run starts", 0, 1},
      {"damping_rate", T::Real, "1/s", "uniform velocity damping dv/dt = -zeta v during the run (0 = none)", 0, 1e6},
      {"seed", T::Integer, "", "random seed", 0, 4294967295.0},
      {"fault_nan_step", T::Integer, "", "test hook: poison a velocity before this step (0 = off)", 0, 1e9},
  };
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string range_text(const ParamSpec& s) {
  if (s.type == ParamType::Choice) {
    std::string c;
    for (auto choice : s.choices) c += (c.empty() ? "" : "|") + std::string(choice);
    return "one of " + c;
  }
  if (s.type == ParamType::Flag) return "true or false";
  std::string text = fmt::format("{}{:g}, {:g}]", s.min_open ? "(" : "[", s.min, s.max);
  if (!s.unit.empty()) text += " " + std::string(s.unit);
  if (s.allow_auto) text += " or auto";
  return "in " + text;
}

bool parse_number(std::string_view text, double& out) {
  const char* first = text.data();
  const char* last = first + text.size();
  auto [ptr, ec] = std::from_chars(first, last, out);
  return ec == std::errc() && ptr == last && std::isfinite(out);
}

// Checks `value` against the spec; returns an error message or "".
std::string check_value(const ParamSpec& s, std::string_view value) {
  const std::string name(s.name);
  const std::string shown(value);
  const auto reject = [&] {
    return fmt::format("parameter {} = '{}' is not valid: expected a value {}", name, shown, range_text(s));
  };
  switch (s.type) {
    case ParamType::Choice:
      return std::find(s.choices.begin(), s.choices.end(), value) != s.choices.end() ? "" : reject();
    case ParamType::Flag:
      return value == "true" || value == "false" ? "" : reject();
    case ParamType::Real:
    case ParamType::Integer: {
      if (s.allow_auto && value == "auto") return "";
      double x;
      if (!parse_number(value, x)) return reject();
      if (s.type == ParamType::Integer && x != std::floor(x)) return reject();
      const bool low_ok = s.min_open ? x > s.min : x >= s.min;
      if (!low_ok || x > s.max) return reject();
      return "";
    }
  }
  return reject();
}
}  // namespace

const std::vector<ParamSpec>& parameter_registry() {
  static const std::vector<ParamSpec> registry = make_registry();
  return registry;
}

const ParamSpec* find_parameter(std::string_view name) {
  for (const auto& s : parameter_registry())
    if (s.name == name) return &s;
  return nullptr;
}

std::string closest_parameter(std::string_view name) {
  std::string best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const auto& s : parameter_registry()) {
    const std::size_t d = edit_distance(name, s.name);
    if (d < best_distance) best_distance = d, best = std::string(s.name);
  }
  return best;
}

void ParamSet::define(std::string_view name, std::string_view default_value) {
  const ParamSpec* spec = find_parameter(name);
  if (!spec) throw std::logic_error(fmt::format("scene defines unregistered parameter {}", name));
  if (auto error = check_value(*spec, default_value); !error.empty())
    throw std::logic_error("scene default: " + error);
  store(*spec, default_value);
}

void ParamSet::store(const ParamSpec& spec, std::string_view text) {
  ParamValue v{&spec, std::string(text)};
  v.is_auto = text == "auto";
  if ((spec.type == ParamType::Real || spec.type == ParamType::Integer) && !v.is_auto) parse_number(text, v.number);
  values_.insert_or_assign(std::string(spec.name), std::move(v));
}

void ParamSet::set(std::string_view name, std::string_view value) {
  const ParamSpec* spec = find_parameter(name);
  if (!spec)
    throw BadInput(fmt::format("unknown parameter '{}' (did you mean '{}'?)", name, closest_parameter(name)));
  if (!has(name))
    throw BadInput(fmt::format("parameter {} does not apply to scene {}", name, scene_));
  if (auto error = check_value(*spec, value); !error.empty()) throw BadInput(error);
  store(*spec, value);
}

void ParamSet::resolve(std::string_view name, double number) {
  store(*value(name).spec, fmt::format("{:.17g}", number));
}

const ParamValue& ParamSet::value(std::string_view name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) throw std::logic_error(fmt::format("scene reads undefined parameter {}", name));
  return it->second;
}

bool ParamSet::is_auto(std::string_view name) const { return value(name).is_auto; }

double ParamSet::real(std::string_view name) const {
  const ParamValue& v = value(name);
  if (v.is_auto || (v.spec->type != ParamType::Real && v.spec->type != ParamType::Integer))
    throw std::logic_error(fmt::format("parameter {} = {} read as a number", name, v.text));
  return v.number;
}

long ParamSet::integer(std::string_view name) const { return static_cast<long>(real(name)); }
std::string ParamSet::choice(std::string_view name) const { return value(name).text; }
bool ParamSet::flag(std::string_view name) const { return value(name).text == "true"; }

std::pair<std::string, std::string> split_assignment(std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw BadInput(fmt::format("--set expects KEY=VALUE, got '{}'", assignment));
  return {std::string(assignment.substr(0, eq)), std::string(assignment.substr(eq + 1))};
}

}  // namespace sph::scenarios
