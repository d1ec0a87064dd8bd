#include "particles.hpp"

#include <algorithm>
#include <stdexcept>

namespace sph::engine {

template <int D>
void Particles<D>::permute(std::span<const std::uint32_t> order) {
  if (order.size() != size()) throw std::invalid_argument("permute: order has the wrong length");
  for_each_field([&](auto& field) {
    std::remove_reference_t<decltype(field)> reordered(field.size());
    for (std::size_t n = 0; n < order.size(); ++n) reordered[n] = field[order[n]];
    field.swap(reordered);
  });
}

template <int D>
std::size_t Particles<D>::count(Kind k) const {
  return static_cast<std::size_t>(std::count(kind.begin(), kind.end(), k));
}

template struct Particles<2>;
template struct Particles<3>;

}  // namespace sph::engine
