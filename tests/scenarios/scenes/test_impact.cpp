// Scene impact (scenarios/scenes/impact.cpp): regression values of short, coarse impacts, so that
// any change in the numerics is noticed. These are not physics checks (the resolution is far too
// coarse for that: see README); a change that moves them must say why in the README. History:
// the neighbour-list skin went from 0.5 to 0.3 dx (lists re-ordered: φ_max moved by 5e-12); the
// 3D default h/dx went from 1.3 to 2 (README, "Why h/dx = 2": φ_max 1.4085 → 1.3466, 848 → 547 steps).
#include <doctest/doctest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "support/command.hpp"

namespace {
nlohmann::json run_impact(int dim, const char* dx) {
  return sph::test::run_summary(std::string("run impact --dim ") + std::to_string(dim) + " --set dx=" + dx +
                                    " --set t_end=4e-3 --set frame_every=0",
                                "impact");
}
}  // namespace

TEST_CASE("impact regression: 2D, dx = 0.08 mm, 4 ms") {
  const auto s = run_impact(2, "0.08e-3");
  CHECK(s["phi_max"].get<double>() == doctest::Approx(1.6312931719805828).epsilon(1e-12));
  CHECK(s["t_phi_max_ms"].get<double>() == doctest::Approx(3.551544843807605).epsilon(1e-12));
  CHECK(s["steps"].get<int>() == 1691);
  CHECK(s["checksum"].get<std::string>() == "1374f58aeb7d4f52");
  CHECK(s["phi_spread_max"].get<double>() == doctest::Approx(1.9598368776234896).epsilon(1e-12));
}

TEST_CASE("impact regression: 3D, dx = 0.2 mm, 4 ms") {
  const auto s = run_impact(3, "0.2e-3");
  CHECK(s["phi_max"].get<double>() == doctest::Approx(1.3466274324263052).epsilon(1e-12));
  CHECK(s["t_phi_max_ms"].get<double>() == doctest::Approx(2.898009996634141).epsilon(1e-12));
  CHECK(s["steps"].get<int>() == 547);
  CHECK(s["checksum"].get<std::string>() == "ea7ed64d516c6d4e");
  CHECK(s["phi_spread_max"].get<double>() == doctest::Approx(1.4225402938286058).epsilon(1e-12));
  // The spread counts every fluid particle, those in contact included, from a centre that an
  // axisymmetric impact keeps within a spacing of the contact patch's: it cannot fall below φ_max
  // by more than dx/d0 (0.09 here).
  CHECK(s["phi_spread_max"].get<double>() >= s["phi_max"].get<double>() - 0.2e-3 / 2.18e-3);
}
