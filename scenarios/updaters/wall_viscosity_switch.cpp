#include "wall_viscosity_switch.hpp"

#include <algorithm>

namespace sph::scenarios {

template <int D>
void WallViscositySwitch<D>::update(engine::Simulation<D>& sim) {
  if (switched_) return;
  const double t = sim.time();
  const ContactLine line = contact_line<D>(sim.particles(), geometry_, geometry_.contact_height);
  recent_.emplace_back(t, line.phi);
  const auto stale = std::find_if(recent_.begin(), recent_.end(), [&](const auto& r) { return r.first >= t - window_; });
  recent_.erase(recent_.begin(), stale);
  double smooth = 0.0;
  for (const auto& [time, phi] : recent_) smooth += phi / recent_.size();
  if (line.count == 0) return;
  smooth_max_ = std::max(smooth_max_, smooth);
  if (smooth < 0.98 * smooth_max_) {
    switched_ = t, switched_step_ = sim.steps();
    sim.set_wall_viscosity(nu_recoil_);
  }
}

template <int D>
void WallViscositySwitch<D>::report(nlohmann::json& summary) const {
  summary["wall_viscosity_switch"] = {
      {"t_s", switched_ ? nlohmann::json(*switched_) : nlohmann::json(nullptr)},
      {"step", switched_ ? nlohmann::json(switched_step_) : nlohmann::json(nullptr)},
      {"nu_recoil_m2_per_s", nu_recoil_},
      {"window_s", window_}};
}

template <int D>
void WallViscositySwitch<D>::save(engine::io::BinaryWriter& out) const {
  out.put(recent_), out.put(smooth_max_), out.put(switched_), out.put(switched_step_);
}

template <int D>
void WallViscositySwitch<D>::load(engine::io::BinaryReader& in) {
  in.get(recent_), in.get(smooth_max_), in.get(switched_), in.get(switched_step_);
}

template class WallViscositySwitch<2>;
template class WallViscositySwitch<3>;

}  // namespace sph::scenarios
