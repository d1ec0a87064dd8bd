// The fluid-force stage once per pair on clusters (engine/stages/fluid_forces.hpp): for every
// combination of its forms (eq. 2's sum form or the tensile control, Morris's viscosity or the
// artificial viscosity, with or without the artificial stress, the Verlet rate, δ-SPH off or in
// Fourtakas's or Antuono's form) its outputs equal the direct sum over every fluid pair within the
// support, each pair seen from i, transcribed here from the equations; wall and removed particles
// get zero. And splitting the clusters into ranges run in another order gives the same bits.
//
// Tolerance: the same terms in another order, each also rounded once to the fixed-point sums'
// resolution, bound · 2^-62, where the bound is the most pairs a particle can be in (here up to
// ~3,000) times the largest term: ≤ 1e-15 of the largest term per term, ≤ 1e-12 of a particle's
// sum of term magnitudes over its few hundred terms. A sign or a factor wrong in j's half moves
// the result by the size of a term, 1e-3 or more of that sum.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "engine/cell_list.hpp"
#include "engine/neighbour_list.hpp"
#include "kernels/quintic_mod.hpp"
#include "support/fluid_forces.hpp"
#include "support/pair_state.hpp"

using namespace sph;
using engine::Kind;
using engine::Vec;

namespace {
struct Forms {
  double epsilon, alpha;
  bool control, rate;
  int diffusion;  // 0 off, 1 Fourtakas, 2 Antuono
};

// A jittered block of fluid over two layers of wall, one fluid particle removed, with random ρ,
// ρ̄, p, v and ⟨∇ρ⟩ of an impact's sizes.
template <int D>
struct Scene {
  static constexpr double dx = 1e-4, h = 2 * dx, c0 = 10.0, rho0 = 1000.0, g = 9.81;  // SI
  kernels::QuinticMod<D> W{h};
  std::vector<Vec<D>> x, v, gradient;
  std::vector<Kind> kind;
  std::vector<double> mass, rho, mean, p, p_rho2, tension;
  engine::NeighbourList list;

  Scene() {
    std::mt19937_64 rng(11 + D);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const int side = D == 2 ? 12 : 6, wall_side = side + 4;
    const auto add = [&](Vec<D> at, Kind k) { x.push_back(at), kind.push_back(k); };
    for (int cell = 0; cell < std::pow(wall_side, D - 1) * 2; ++cell) {
      Vec<D> at;
      int rest = cell;
      for (int d = 0; d + 1 < D; ++d) at[d] = (rest % wall_side - 2) * dx, rest /= wall_side;
      at[D - 1] = -(rest + 1) * dx;
      add(at, Kind::Wall);
    }
    for (int cell = 0; cell < std::pow(side, D) * (D == 2 ? 0.75 : 1.0); ++cell) {
      Vec<D> at;
      int rest = cell;
      for (int d = 0; d + 1 < D; ++d) at[d] = (rest % side + 0.2 * u(rng)) * dx, rest /= side;
      at[D - 1] = (rest + 0.2 * u(rng)) * dx;
      add(at, Kind::Fluid);
    }
    kind[kind.size() / 2] = Kind::Removed;
    const std::size_t n = x.size();
    for (std::size_t i = 0; i < n; ++i) {
      mass.push_back(rho0 * std::pow(dx, D) * (1.0 + 0.01 * u(rng)));
      rho.push_back(rho0 + 5.0 * u(rng)), mean.push_back(rho0 + 2.0 * u(rng));
      p.push_back(100.0 * u(rng)), p_rho2.push_back(p[i] / (rho[i] * rho[i]));
      tension.push_back(std::min(p[i], 0.0) / (rho[i] * rho[i]));
      Vec<D> vi, gi;
      for (int d = 0; d < D; ++d) vi[d] = 0.3 * u(rng), gi[d] = 1e4 * u(rng);
      v.push_back(vi), gradient.push_back(gi);
    }
    engine::CellListSearch<D> cells;
    cells.build(x, W.support(), kind);
    engine::build_neighbour_list<D>(cells, x, kind, W.support(), 0.0, list);
  }

  engine::DensityDiffusion diffusion_model() const { return {0.1, h, c0, rho0, g, 0.01 * h * h}; }

  struct Out {
    std::vector<Vec<D>> acceleration;
    std::vector<double> nearest, rate, diffusion;
  };
  Out stage(const Forms& f, std::size_t ranges) const {
    const std::size_t n = x.size();
    Out out{std::vector<Vec<D>>(n), std::vector<double>(n), std::vector<double>(f.rate ? n : 0),
            std::vector<double>(f.diffusion ? n : 0)};
    const engine::DiffusionPart<D> diffusion{diffusion_model(), f.diffusion == 2, out.diffusion};
    test::fluid_forces<D>(list, W, {1e-6, 0.01 * h * h, f.alpha, c0, h}, {f.epsilon, W.W(dx)}, {f.control, 0.95}, kind,
                          test::pair_state<D>(x, mass, rho, p_rho2, mean), test::pair_motion<D>(v), gradient, p, tension,
                          diffusion, out.acceleration, out.nearest, out.rate, ranges);
    return out;
  }
};

template <int D>
void check_against_direct_sum(const Scene<D>& s, const Forms& f) {
  const std::size_t n = s.x.size();
  const auto out = s.stage(f, 1);
  const double nu = 1e-6, eta2 = 0.01 * s.h * s.h, support = s.W.support(), reference_W = s.W.W(s.dx);
  const auto diffused = [&](std::size_t k) { return s.rho[k] - s.mean[k]; };
  std::size_t inside_tension = 0, checked = 0;
  for (std::size_t i = 0; i < n; ++i) {
    CAPTURE(i);
    if (s.kind[i] != Kind::Fluid) {  // no part in the fluid forces
      CHECK(out.acceleration[i] == Vec<D>::Zero());
      CHECK(out.nearest[i] == std::numeric_limits<double>::infinity());
      if (f.rate) CHECK(out.rate[i] == 0.0);
      if (f.diffusion) CHECK(out.diffusion[i] == 0.0);
      continue;
    }
    Vec<D> sum_form = Vec<D>::Zero(), difference_form = Vec<D>::Zero();
    double magnitude = 0, concentration = s.mass[i] / s.rho[i] * s.W.W(0.0), rate = 0, rate_magnitude = 0;
    double diffusion = 0, diffusion_magnitude = 0, nearest = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < n; ++j) {
      const Vec<D> xij = s.x[i] - s.x[j], vij = s.v[i] - s.v[j];
      const double r = xij.norm();
      if (j == i || s.kind[j] != Kind::Fluid || r >= support) continue;
      const double F = s.W.dW(r) / r, mj = s.mass[j], Vj = mj / s.rho[j];
      nearest = std::min(nearest, r);
      // Eq. 2, −m_j (p_i/ρ_i² + p_j/ρ_j²) ∇_i W_ij, or the control's −m_j (p_j − p_i)/(ρ_i ρ_j) ∇_i W_ij.
      const Vec<D> pressure = -mj * (s.p_rho2[i] + s.p_rho2[j]) * F * xij;
      const Vec<D> difference = -mj * (s.p[j] - s.p[i]) / (s.rho[i] * s.rho[j]) * F * xij;
      Vec<D> others = Vec<D>::Zero();
      if (f.epsilon > 0) {  // −m_j (R_i + R_j) f⁴ ∇_i W_ij, R = ε |min(p, 0)|/ρ²
        const double w = s.W.W(r) / reference_W;
        others += -mj * f.epsilon * (std::abs(s.tension[i]) + std::abs(s.tension[j])) * std::pow(w, 4) * F * xij;
      }
      if (f.alpha > 0) {  // −m_j Π_ij ∇_i W_ij for approaching pairs
        const double vx = vij.dot(xij);
        const double pi = vx < 0 ? -f.alpha * s.c0 * s.h * vx / (0.5 * (s.rho[i] + s.rho[j]) * (r * r + eta2)) : 0.0;
        others += -mj * pi * F * xij;
      } else {  // Morris (eq. 3)
        others += mj * 4.0 * nu * F * r * r / ((s.rho[i] + s.rho[j]) * (r * r + eta2)) * vij;
      }
      sum_form += pressure + others, difference_form += difference + others;
      magnitude += pressure.norm() + difference.norm() + others.norm();
      concentration += Vj * s.W.W(r);
      rate += mj * F * vij.dot(xij), rate_magnitude += std::abs(mj * F * vij.dot(xij));
      double psi = diffused(j) - diffused(i);
      psi += f.diffusion == 2 ? 0.5 * (s.gradient[i] + s.gradient[j]).dot(xij)
                              : -s.diffusion_model().hydrostatic() * xij[D - 1];
      const double term = -Vj * psi * F * r * r / (r * r + s.diffusion_model().eta2);
      diffusion += term, diffusion_magnitude += std::abs(term);
    }
    const bool inside = concentration >= 0.95 || !s.list.of(i, engine::Segment::WallNear).empty();
    const bool controlled = f.control && s.p[i] < 0 && inside;
    inside_tension += controlled;
    const Vec<D>& expected = controlled ? difference_form : sum_form;
    CHECK((out.acceleration[i] - expected).norm() <= 1e-12 * magnitude);
    CHECK(out.nearest[i] == doctest::Approx(nearest).epsilon(1e-15));
    if (f.rate) CHECK(std::abs(out.rate[i] - rate) <= 1e-12 * rate_magnitude);
    const double scale = s.diffusion_model().scale();
    if (f.diffusion) CHECK(std::abs(out.diffusion[i] - scale * diffusion) <= 1e-12 * scale * diffusion_magnitude);
    ++checked;
  }
  CHECK(checked > 80);
  if (f.control) CHECK(inside_tension > 10);  // the difference form is exercised
}
}  // namespace

TEST_CASE_TEMPLATE("fluid forces once per pair: every form equals the direct sum over the pairs", V, Vec<2>, Vec<3>) {
  constexpr int D = V::RowsAtCompileTime;
  const Scene<D> scene;
  for (const double epsilon : {0.0, 0.2})
    for (const double alpha : {0.0, 0.05})
      for (const bool control : {false, true})
        for (const bool rate : {false, true})
          for (const int diffusion : {0, 1, 2}) {
            CAPTURE(epsilon);
            CAPTURE(alpha);
            CAPTURE(control);
            CAPTURE(rate);
            CAPTURE(diffusion);
            check_against_direct_sum<D>(scene, {epsilon, alpha, control, rate, diffusion});
          }
}

TEST_CASE_TEMPLATE("fluid forces once per pair: the same bits whatever the split of the clusters", V, Vec<2>, Vec<3>) {
  constexpr int D = V::RowsAtCompileTime;
  const Scene<D> scene;
  const Forms forms{0.2, 0.0, true, true, 2};
  const auto one = scene.stage(forms, 1), split = scene.stage(forms, 7);
  CHECK(one.acceleration == split.acceleration);
  CHECK(one.nearest == split.nearest);
  CHECK(one.rate == split.rate);
  CHECK(one.diffusion == split.diffusion);
}

TEST_CASE("fluid forces once per pair: no fluid particle left (all removed or wall) is no error") {
  Scene<2> scene;
  for (auto& k : scene.kind) k = k == Kind::Fluid ? Kind::Removed : k;
  const auto out = scene.stage({0.2, 0.05, true, true, 2}, 1);
  for (std::size_t i = 0; i < scene.x.size(); ++i) {
    CHECK(out.acceleration[i] == Vec<2>::Zero());
    CHECK(out.rate[i] == 0.0);
    CHECK(out.diffusion[i] == 0.0);
  }
}
