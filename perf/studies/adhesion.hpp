#pragma once
// `sphdrop study adhesion`: the paper's Fig. 6. The Section 2.1 impact without and with wall
// adhesion (strength k_a/k = 0.3 and 1): how the contact time and the rebound change.
// Writes adhesion.csv.
#include "study_runner.hpp"

namespace sph::studies {

int study_adhesion(const StudyOptions& options);

}  // namespace sph::studies
