#pragma once
// `sphdrop study adhesion`: the paper's Fig. 6. The Section 2.1 impact without and with wall
// adhesion (strength k_a/k = 0.3 and 1): how the contact time and the rebound change.
// Writes adhesion.csv.
#include "study.hpp"

namespace sph::app::studies {

const Study& adhesion_study();  // units: adhesion_0, adhesion_0.3, adhesion_1

}  // namespace sph::app::studies
