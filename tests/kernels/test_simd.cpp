// The SIMD layer (kernels/simd.hpp): a kernel evaluated on a batch equals the scalar kernel lane
// by lane to the last bit (same operations in the same order; no FMA contraction), the lane sum
// has its documented order, the gather reads the strided field it names, and store_kept
// compresses the kept lanes.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "kernels/cubic_spline.hpp"
#include "kernels/quintic_mod.hpp"
#include "kernels/quintic_spline.hpp"
#include "kernels/wendland_c2.hpp"

using sph::kernels::Batch;

namespace {
template <class Kernel>
void check_batch_equals_scalar(const Kernel& W) {
  // Radii across the whole support and past it (R from 0 to 3.5, beyond every kernel's support).
  for (int start = 0; start < 64; start += sph::kernels::batch_lanes) {
    const Batch r([&](auto l) { return (start + static_cast<int>(l)) * 3.5 * W.h / 63.0; });
    const Batch w = W.W(r), dw = W.dW(r), d2w = W.d2W(r);
    for (int l = 0; l < sph::kernels::batch_lanes; ++l) {
      CHECK(w[l] == W.W(r[l]));
      CHECK(dw[l] == W.dW(r[l]));
      CHECK(d2w[l] == W.d2W(r[l]));
    }
  }
}
}  // namespace

TEST_CASE("simd: every kernel on a batch equals the scalar kernel bit for bit, in 2D and 3D") {
  check_batch_equals_scalar(sph::kernels::QuinticMod<3>(1.3e-4));
  check_batch_equals_scalar(sph::kernels::CubicSpline<3>(1.8e-4));
  check_batch_equals_scalar(sph::kernels::WendlandC2<2>(2e-4));
  check_batch_equals_scalar(sph::kernels::QuinticSpline<2>(1e-4));
}

TEST_CASE("simd: the lane sum adds in the fixed order (0+1 + 2+3) + (4+5 + 6+7)") {
  // 1, 1e16, −1e16, … : in this order the small terms survive; a left-to-right sum loses them.
  const std::array<double, 8> v{1.0, 1e16, -1e16, 1.0, 3.0, -3.0, 0.5, 0.25};
  const Batch b([&](auto l) { return v[l]; });
  const double expected = ((v[0] + v[1]) + (v[2] + v[3])) + ((v[4] + v[5]) + (v[6] + v[7]));
  CHECK(sph::kernels::lane_sum(b) == expected);
  double left_to_right = 0.0;
  for (double x : v) left_to_right += x;
  CHECK(left_to_right != expected);  // the order matters for these values, so the check can fail
}

TEST_CASE("simd: gather reads base[stride * index] for each lane") {
  std::vector<double> field(3 * 20);
  for (std::size_t n = 0; n < field.size(); ++n) field[n] = 0.5 * static_cast<double>(n);
  const std::array<std::uint32_t, 8> index{19, 0, 7, 7, 3, 12, 1, 18};
  for (int component = 0; component < 3; ++component) {
    const Batch g = sph::kernels::gather(field.data() + component, index.data(), 3);
    for (int l = 0; l < 8; ++l) CHECK(g[l] == field[3 * index[l] + component]);
  }
}

TEST_CASE("simd: gather_records transposes records[index[l]] into one batch per field") {
  std::vector<std::array<double, 4>> records(20);
  for (std::size_t n = 0; n < records.size(); ++n)
    for (std::size_t f = 0; f < 4; ++f) records[n][f] = static_cast<double>(10 * n + f) + 0.25;
  const std::array<std::uint32_t, 8> index{19, 0, 7, 7, 3, 12, 1, 18};  // repeats, as padding lanes do
  const auto fields = sph::kernels::gather_records(records.data(), index.data());
  for (std::size_t f = 0; f < 4; ++f)
    for (std::size_t l = 0; l < 8; ++l) CHECK(fields[f][l] == records[index[l]][f]);
}

TEST_CASE("simd: gather_records of 8 doubles transposes records[index[l]] into one batch per field, gather_first_four its first four") {
  std::vector<std::array<double, 8>> records(20);
  for (std::size_t n = 0; n < records.size(); ++n)
    for (std::size_t f = 0; f < 8; ++f) records[n][f] = static_cast<double>(10 * n + f) + 0.25;
  const std::array<std::uint32_t, 8> index{19, 0, 7, 7, 3, 12, 1, 18};
  const auto fields = sph::kernels::gather_records(records.data(), index.data());
  const auto leading = sph::kernels::gather_first_four(records.data(), index.data());
  for (std::size_t f = 0; f < 8; ++f)
    for (std::size_t l = 0; l < 8; ++l) {
      CHECK(fields[f][l] == records[index[l]][f]);
      if (f < 4) CHECK(leading[f][l] == records[index[l]][f]);
    }
}

TEST_CASE("simd: store_kept writes the kept lanes' index and value in lane order, for every mask") {
  struct Record {
    Record() = default;
    Record(std::uint32_t j, double v) : index(j), value(v) {}
    std::uint32_t index = 0;
    double value = 0.0;
  };
  const std::array<std::uint32_t, 8> index{40, 41, 7, 1u << 31, 0xFFFFFFFFu, 3, 12, 9};  // the top bits too
  const Batch value([](auto l) { return -1.5 + 0.25 * static_cast<double>(l); });
  for (unsigned bits = 0; bits < 256; ++bits) {
    const Batch bit([&](auto l) { return static_cast<double>((bits >> l) & 1u); });
    const sph::kernels::BatchMask keep = bit > 0.0;
    std::array<Record, 8> out{};
    const int count = sph::kernels::store_kept(keep, index.data(), value, out.data());
    REQUIRE(count == __builtin_popcount(bits));
    int n = 0;
    for (int l = 0; l < 8; ++l)
      if ((bits >> l) & 1u) {
        CHECK(out[static_cast<std::size_t>(n)].index == index[static_cast<std::size_t>(l)]);
        CHECK(out[static_cast<std::size_t>(n)].value == value[l]);
        ++n;
      }
  }
}
