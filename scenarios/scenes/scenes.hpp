#pragma once
// The named scenes' factories (one file each in this folder); scene_registry() lists them.
#include <memory>

#include "scenarios/scene.hpp"

namespace sph::scenarios {

std::unique_ptr<Scene> make_still_drop();
std::unique_ptr<Scene> make_drop_on_wall();
std::unique_ptr<Scene> make_oscillation();
std::unique_ptr<Scene> make_laplace();
std::unique_ptr<Scene> make_square();
std::unique_ptr<Scene> make_impact();
std::unique_ptr<Scene> make_lattice();
std::unique_ptr<Scene> make_dam_break();

}  // namespace sph::scenarios
