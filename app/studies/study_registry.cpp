#include "adhesion.hpp"
#include "calibrate_tension.hpp"
#include "convergence.hpp"
#include "stability.hpp"
#include "study.hpp"
#include "table1.hpp"
#include "wall_viscosity.hpp"

namespace sph::app::studies {

const Study* find_study(const std::string& name) {
  for (const Study* study : {&table1_study(), &stability_study(), &convergence_study(), &wall_viscosity_study(),
                             &adhesion_study(), &wall_viscosity_calibration(), &tension_calibration()})
    if (study->name() == name) return study;
  return nullptr;
}

}  // namespace sph::app::studies
