#pragma once
// Scene object: the optional wall adhesion (the paper's Fig. 6). The paper gives neither its form
// nor its strength; sphdrop uses the cohesion law with the wall as partner on the pressure
// kernel's range, a_i = 2 k_a Σ_wall m_j ∇W(r_ij; h), with k_a = strength × k: strength 0 is a
// perfectly non-wetting wall, and strength ~1 pulls on fluid about as hard as fluid does.
#include "engine/model.hpp"

namespace sph::scenarios {

struct Adhesion {
  double strength = 0.0;  // k_a / k
  void apply(engine::Model& model) const {
    model.adhesion = strength > 0.0 && model.cohesion_k > 0.0 && model.wall;
    model.adhesion_k = strength * model.cohesion_k;
  }
};

}  // namespace sph::scenarios
