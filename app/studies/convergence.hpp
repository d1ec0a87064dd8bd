#pragma once
// `sphdrop study convergence`: error against run time. The Section 2.1 impact (ν' = 1e-2 m²/s,
// to φ_max) in 2D at dx = 0.16, 0.08, 0.04, 0.02 mm and in 3D at dx = 0.16, 0.12, 0.1, 0.08,
// 0.0667, 0.05 mm (about 44,000 fluid particles at the finest: some 20 minutes a kernel on 2
// threads), for the modified quintic, cubic and Wendland C2 pressure kernels, or the one
// `--set kernel=…` names: φ_max, its error against the
// experiment and against the kernel's finest run, the L2 distance of φ(t) from the finest run,
// wall time, steps and particles; the observed order of convergence; and which kernel and
// resolution reach a stated accuracy soonest. Writes convergence.csv and convergence.png.
#include "study.hpp"

namespace sph::app::studies {

// One unit a run. arguments: "dims", the dimensions to run (the study's own list of dx per
// dimension); "kernels", optional, the kernels to compare (all three without it).
const Study& convergence_study();

}  // namespace sph::app::studies
