// Regression tests for every smoothing kernel in every dimension (kernels/*.hpp).
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "kernels/kernel_kind.hpp"
#include "quadrature.hpp"

using namespace sph::kernels;

#define SPH_ALL_KERNELS                                                                       \
  QuinticMod<1>, QuinticMod<2>, QuinticMod<3>, CubicSpline<1>, CubicSpline<2>, CubicSpline<3>, \
      WendlandC2<1>, WendlandC2<2>, WendlandC2<3>, QuinticSpline<1>, QuinticSpline<2>,        \
      QuinticSpline<3>

template <class K>
struct dimension_of;
template <template <int> class K, int D>
struct dimension_of<K<D>> {
  static constexpr int value = D;
};

TEST_CASE_TEMPLATE("kernel integrates to one (quadrature, 1e-6)", K, SPH_ALL_KERNELS) {
  constexpr int D = dimension_of<K>::value;
  for (double h : {1.0, 0.37, 2.5e-4}) {
    const K kernel(h);
    const double integral =
        sph::test::radial_integral<D>([&](double r) { return kernel.W(r); }, h, K::support_factor);
    CAPTURE(h);
    CHECK(integral == doctest::Approx(1.0).epsilon(1e-6));
  }
}

TEST_CASE_TEMPLATE("kernel derivatives equal finite differences of W", K, SPH_ALL_KERNELS) {
  const double h = 0.7;
  const K kernel(h);
  // Central differences with step δ = 1e-5 h have truncation error ~δ² W''' ≈ 1e-10 relative
  // and round-off ~ε/δ ≈ 1e-11, so 1e-6 of the kernel's scale is a safe bound away from the
  // break points (R = 1, 2, 3), where the derivatives are only piecewise smooth.
  const double delta = 1e-5 * h;
  const double scale_dW = kernel.alpha / h, scale_d2W = kernel.alpha / (h * h);
  for (double R = 0.05; R < K::support_factor; R += 0.0731) {
    if (std::abs(R - std::round(R)) < 1e-3) continue;
    const double r = R * h;
    const double fd1 = (kernel.W(r + delta) - kernel.W(r - delta)) / (2 * delta);
    const double fd2 = (kernel.dW(r + delta) - kernel.dW(r - delta)) / (2 * delta);
    CAPTURE(R);
    CHECK(std::abs(kernel.dW(r) - fd1) < 1e-6 * scale_dW);
    CHECK(std::abs(kernel.d2W(r) - fd2) < 1e-6 * scale_d2W);
  }
}

TEST_CASE_TEMPLATE("kernel has compact support and is non-negative", K, SPH_ALL_KERNELS) {
  const double h = 1.3;
  const K kernel(h);
  CHECK(kernel.support() == doctest::Approx(K::support_factor * h));
  for (double f : {1.0, 1.0 + 1e-12, 1.01, 1.5, 10.0}) {
    const double r = f * kernel.support();
    CHECK(kernel.W(r) == 0.0);
    CHECK(kernel.dW(r) == 0.0);
    CHECK(kernel.d2W(r) == 0.0);
  }
  for (double R = 0.0; R < K::support_factor; R += 0.01) {
    CHECK(kernel.W(R * h) >= 0.0);
    CHECK(kernel.dW(R * h) <= 0.0);  // monotone: repulsive pressure gradient everywhere
  }
  CHECK(kernel.W(0.999 * kernel.support()) > 0.0);
}

TEST_CASE_TEMPLATE("modified quintic: d2W/dr2 >= 0 on the whole support", K, QuinticMod<1>,
                   QuinticMod<2>, QuinticMod<3>) {
  const K kernel(1.0);
  for (double R = 0.0; R <= 2.0; R += 1e-3) CHECK(kernel.d2W(R) >= 0.0);
  // dW/dR(0) = -1.25 α_d: the gradient does not vanish at the origin (MODEL.md fact 4).
  CHECK(kernel.dW(0.0) == doctest::Approx(-1.25 * kernel.alpha));
}

TEST_CASE_TEMPLATE("bell-shaped kernels: d2W/dr2 < 0 near the origin", K, CubicSpline<1>,
                   CubicSpline<2>, CubicSpline<3>, WendlandC2<2>, WendlandC2<3>,
                   QuinticSpline<2>, QuinticSpline<3>) {
  const K kernel(1.0);
  CHECK(kernel.d2W(0.0) < 0.0);
  CHECK(kernel.d2W(0.2) < 0.0);
  CHECK(kernel.dW(0.0) == doctest::Approx(0.0).scale(kernel.alpha));
}

TEST_CASE("1D modified quintic: the paper's printed 2/h fails normalisation, 1/h passes") {
  const double h = 0.5;
  const QuinticMod<1> kernel(h);
  const double with_one_over_h =
      sph::test::radial_integral<1>([&](double r) { return kernel.W(r); }, h, 2.0);
  CHECK(kernel.alpha == doctest::Approx(1.0 / h));
  CHECK(with_one_over_h == doctest::Approx(1.0).epsilon(1e-9));
  const double paper_alpha = 2.0 / h;
  const double with_two_over_h = with_one_over_h * paper_alpha / kernel.alpha;
  CHECK(with_two_over_h == doctest::Approx(2.0).epsilon(1e-9));
}

TEST_CASE("known kernel values") {
  // Hand-evaluated from the formulas in the headers, h = 1 (α_d · h^D = unit_normalisation).
  const double a2q = 21.0 / (8.0 * pi), a3q = 21.0 / (10.0 * pi);
  CHECK(QuinticMod<2>(1.0).W(0.0) == doctest::Approx(a2q));
  CHECK(QuinticMod<3>(1.0).W(1.0) == doctest::Approx(a3q * 7.0 / 64.0));   // (1/2)^4 · 7/4
  CHECK(QuinticMod<3>(1.0).dW(1.0) == doctest::Approx(a3q * -25.0 / 64.0)); // (5/64)(−1)^3·5
  CHECK(QuinticMod<3>(1.0).d2W(1.0) == doctest::Approx(a3q * 15.0 / 16.0));
  CHECK(QuinticMod<3>(2.0).W(2.0) == doctest::Approx(a3q / 8.0 * 7.0 / 64.0));  // h^3 = 8
  const double a2c = 15.0 / (7.0 * pi), a3c = 3.0 / (2.0 * pi);
  CHECK(CubicSpline<2>(1.0).W(0.0) == doctest::Approx(a2c * 2.0 / 3.0));
  CHECK(CubicSpline<3>(1.0).W(1.0) == doctest::Approx(a3c / 6.0));
  CHECK(CubicSpline<3>(1.0).W(1.5) == doctest::Approx(a3c * 0.125 / 6.0));
  CHECK(CubicSpline<3>(1.0).dW(1.0) == doctest::Approx(-a3c * 0.5));
  CHECK(CubicSpline<3>(1.0).d2W(0.0) == doctest::Approx(-2.0 * a3c));
  CHECK(WendlandC2<2>(1.0).W(0.0) == doctest::Approx(7.0 / (4.0 * pi)));
  CHECK(WendlandC2<3>(1.0).W(1.0) == doctest::Approx(21.0 / (16.0 * pi) * 3.0 / 16.0));
  CHECK(QuinticSpline<3>(1.0).W(0.0) == doctest::Approx(66.0 / (120.0 * pi)));  // 243−192+15
  CHECK(QuinticSpline<2>(1.0).W(2.0) == doctest::Approx(7.0 / (478.0 * pi)));
}

TEST_CASE("kernel names round-trip") {
  for (const auto& [kind, name] : kernel_names) {
    CHECK(parse_kernel(name) == kind);
    CHECK(to_string(kind) == name);
    const double support = with_kernel<3>(kind, 1.0, [](auto k) { return k.support(); });
    CHECK(support >= 2.0);
  }
  CHECK_FALSE(parse_kernel("gaussian").has_value());
}

// Σ_j W(x − x_j) dx^D, |Σ_j ∇W(x − x_j)| and Σ_j |∇W(x − x_j)| over a regular lattice, at x.
struct LatticeSums {
  double kernel, gradient, gradient_magnitudes;
};
template <int D, class K>
LatticeSums lattice_sums(const K& kernel, double dx, const std::array<double, D>& x) {
  const int reach = static_cast<int>(std::ceil(kernel.support() / dx)) + 1;
  double sum = 0.0, magnitudes = 0.0;
  std::array<double, D> grad{};
  std::array<int, D> n{};
  auto visit = [&](auto&& self, int d) -> void {
    if (d == D) {
      std::array<double, D> xij;
      double r2 = 0.0;
      for (int k = 0; k < D; ++k) xij[k] = x[k] - n[k] * dx, r2 += xij[k] * xij[k];
      const double r = std::sqrt(r2);
      sum += kernel.W(r);
      if (r > 0) {
        for (int k = 0; k < D; ++k) grad[k] += kernel.dW(r) * xij[k] / r;
        magnitudes += std::abs(kernel.dW(r));
      }
      return;
    }
    for (n[d] = -reach; n[d] <= reach; ++n[d]) self(self, d + 1);
  };
  visit(visit, 0);
  double g2 = 0.0;
  for (double g : grad) g2 += g * g;
  const double volume = std::pow(dx, D);
  return {sum * volume, std::sqrt(g2) * volume, magnitudes * volume};
}

TEST_CASE_TEMPLATE("lattice: kernel sum ~ 1, gradient sum ~ 0 in the interior", K, QuinticMod<2>,
                   QuinticMod<3>, CubicSpline<2>, CubicSpline<3>, WendlandC2<2>, WendlandC2<3>,
                   QuinticSpline<2>, QuinticSpline<3>) {
  constexpr int D = dimension_of<K>::value;
  const double dx = 1e-4;
  // Per-kernel bounds, measured and then rounded up. A smooth bell-shaped kernel reproduces its
  // integral to within its Fourier transform at the lattice wavenumber: under 1% at h/dx = 1.3.
  // The modified quintic has a cusp at the origin (dW/dr(0) ≠ 0), so its transform decays only
  // like 1/k²: the sum at a lattice node, which gives the cusp full weight, is off by 11% (2D)
  // and 8% (3D) at h/dx = 1.3 and by 3% and 1.4% at h/dx = 2. A wrong normalisation errs by far
  // more. Gradient sums are measured relative to Σ|∇W|, the scale of one side of the sum.
  const bool cusp = std::string_view(K::name) == "quintic-mod";
  const double sum_bound_13 = cusp ? 0.12 : 0.01, sum_bound_20 = cusp ? 0.035 : 0.005;
  const double grad_bound = cusp ? 0.035 : 0.01;
  std::array<double, D> node{}, off{};
  for (int k = 0; k < D; ++k) off[k] = (0.31 + 0.17 * k) * dx;  // a generic off-lattice point

  // The 3h-support quintic spline at h/dx = 1.3/1.5 sees about as many neighbours as the others.
  const double scale = K::support_factor > 2.0 ? 1.0 / 1.5 : 1.0;
  for (const auto& [h_over_dx, sum_bound] : {std::pair{1.3, sum_bound_13}, std::pair{2.0, sum_bound_20}}) {
    const K kernel(h_over_dx * scale * dx);
    const auto at_node = lattice_sums<D>(kernel, dx, node);
    const auto at_off = lattice_sums<D>(kernel, dx, off);
    CAPTURE(h_over_dx);
    CAPTURE(at_node.kernel);
    CAPTURE(at_off.kernel);
    CHECK(at_node.kernel == doctest::Approx(1.0).epsilon(sum_bound));
    CHECK(at_off.kernel == doctest::Approx(1.0).epsilon(sum_bound));
    CHECK(at_node.gradient < 1e-12 * at_node.gradient_magnitudes);  // exact cancellation by symmetry
    CHECK(at_off.gradient < grad_bound * at_off.gradient_magnitudes);
  }
}

// max_abs_dW bounds the fixed-point sums of the once-per-pair stages (engine/fixed_point_sum.hpp):
// it must be the peak, not a guess. Sampled on 20,000 intervals the sampled peak is within
// (Δr)² |d³W|/8 ≈ 1e-9 of the true one, so 1e-7 tells the peak from any other point.
TEST_CASE_TEMPLATE("max_abs_dW is the largest |dW/dr| over the support", K, CubicSpline<2>, CubicSpline<3>, QuinticMod<2>,
                   QuinticMod<3>, WendlandC2<2>, WendlandC2<3>, QuinticSpline<2>, QuinticSpline<3>) {
  const K W(2e-4);
  double sampled = 0.0;
  for (int s = 0; s <= 20000; ++s) sampled = std::max(sampled, std::abs(W.dW(W.support() * s / 20000.0)));
  CHECK(W.max_abs_dW() == doctest::Approx(sampled).epsilon(1e-7));
  CHECK(W.max_abs_dW() >= sampled * (1.0 - 1e-15));
}
