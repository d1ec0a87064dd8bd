#include "particles.hpp"

#include <algorithm>
#include <stdexcept>

namespace sph::engine {

template <int D>
void Particles<D>::permute(std::span<const std::uint32_t> order, Particles& spare) {
  if (order.size() != size()) throw std::invalid_argument("permute: order has the wrong length");
  zip_fields(
      [&](auto& field, auto& reordered) {
        reordered.resize(field.size());
        for (std::size_t n = 0; n < order.size(); ++n) reordered[n] = field[order[n]];
        field.swap(reordered);
      },
      *this, spare);
}

template <int D>
std::size_t Particles<D>::count(Kind k) const {
  return static_cast<std::size_t>(std::count(kind.begin(), kind.end(), k));
}

template struct Particles<2>;
template struct Particles<3>;

}  // namespace sph::engine
