#include "wall.hpp"

#include "adhesion.hpp"

#include <spdlog/fmt/fmt.h>

#include <cmath>

namespace sph::scenarios {

void declare_wall(ParamSet& p) {
  p.define("gravity", "9.81");
  p.define("nu_wall", "1e-2");
  p.define("wall_drag", "implicit");
  p.define("wall_friction", "full");
  p.define("wall_alpha", "0");
  p.define("wall_boundary", "dynamic");
  p.define("wall_layers", "auto");
  p.define("adhesion", "0");
}

void apply_wall(const ParamSet& p, engine::Model& m) {
  m.wall = true;
  m.gravity = p.real("gravity");
  m.wall_viscosity = p.real("nu_wall");
  m.wall_drag = p.choice("wall_drag") == "explicit" ? engine::WallDrag::Explicit : engine::WallDrag::Implicit;
  m.tangential_wall_friction = p.choice("wall_friction") == "tangential";
  m.wall_artificial_viscosity = p.real("wall_alpha");
  m.wall_boundary = p.choice("wall_boundary") == "extrapolated" ? engine::WallBoundary::Extrapolated
                                                                : engine::WallBoundary::Dynamic;
  Adhesion{p.real("adhesion")}.apply(m);
}

int wall_layers(ParamSet& p, double support, double dx) {
  const int needed = static_cast<int>(std::ceil(support / dx - 1e-9));
  if (p.is_auto("wall_layers")) {
    p.resolve("wall_layers", needed);
    return needed;
  }
  const int layers = static_cast<int>(p.integer("wall_layers"));
  if (layers < needed)
    throw BadInput(fmt::format("parameter wall_layers = {}: the wall must be at least as deep as the kernel "
                               "support {:.3g} m, i.e. wall_layers >= {}", layers, support, needed));
  return layers;
}

template <int D>
std::size_t add_wall(engine::Particles<D>& p, const Wall<D>& wall, double dx, double rho0) {
  const int reach = static_cast<int>(std::ceil(wall.half_width / dx));
  const double mass = rho0 * std::pow(dx, D);
  std::size_t added = 0;
  std::array<int, D> n{};
  auto visit = [&](auto&& self, int d) -> void {
    if (d == D - 1) {
      for (int layer = 0; layer < wall.layers; ++layer) {
        engine::Vec<D> x;
        for (int k = 0; k < D - 1; ++k) x[k] = wall.centre[k] + (n[k] + 0.5) * dx;
        x[D - 1] = wall.surface - (layer + 0.5) * dx;
        p.add(engine::Kind::Wall, mass, x, engine::Vec<D>::Zero(), rho0);
        ++added;
      }
      return;
    }
    for (n[d] = -reach; n[d] < reach; ++n[d]) self(self, d + 1);
  };
  visit(visit, 0);
  return added;
}

template std::size_t add_wall<2>(engine::Particles<2>&, const Wall<2>&, double, double);
template std::size_t add_wall<3>(engine::Particles<3>&, const Wall<3>&, double, double);

}  // namespace sph::scenarios
