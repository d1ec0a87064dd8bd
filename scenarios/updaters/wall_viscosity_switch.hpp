#pragma once
// Updater: the wall viscosity of an impact (the paper's rule), ν' = nu_spread while the drop
// spreads and nu_recoil from the step at which the contact line recedes: φ (the contact diameter,
// scenarios/probes/contact_line.hpp) averaged over the steps of the last `window` of simulated
// time falls below 98 % of the largest such average while the drop touches the wall. Checked
// after every step, so the switch acts at the step it is due, whatever the output intervals.
#include <optional>
#include <utility>
#include <vector>

#include "scenarios/probes/contact_line.hpp"
#include "scenarios/run/operations.hpp"

namespace sph::scenarios {

template <int D>
class WallViscositySwitch final : public Updater<D> {
 public:
  // 0.2 ms: the span of the five samples the impact probe averaged when it switched ν' (at the
  // impact's sample_every of 0.05 ms), so that a rim particle stepping in and out of the contact
  // zone does not trigger it.
  static constexpr double default_window = 0.2e-3;  // s

  WallViscositySwitch(const ContactGeometry<D>& geometry, double nu_recoil, double window = default_window)
      : geometry_(geometry), nu_recoil_(nu_recoil), window_(window) {}
  void update(engine::Simulation<D>& sim) override;
  void report(nlohmann::json& summary) const override;
  void save(engine::io::BinaryWriter& out) const override;
  void load(engine::io::BinaryReader& in) override;

  std::optional<double> switched_at() const { return switched_; }

 private:
  ContactGeometry<D> geometry_;
  double nu_recoil_, window_;
  std::vector<std::pair<double, double>> recent_;  // (t, φ) of the steps in the window
  double smooth_max_ = 0.0;
  std::optional<double> switched_;                 // s
  std::size_t switched_step_ = 0;
};

extern template class WallViscositySwitch<2>;
extern template class WallViscositySwitch<3>;

}  // namespace sph::scenarios
