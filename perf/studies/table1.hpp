#pragma once
// `sphdrop sweep table1`: the paper's Table 1. For each of its five Weber numbers (v0 from
// We = ρ v0² d0 / σ), one impact with the paper's ν' and a ν' calibrated to the experiment's φ_max;
// writes table1.csv and fits ν'(v0) with a parabola (the paper's Fig. 5).
#include "study_runner.hpp"

namespace sph::studies {

int sweep_table1(const StudyOptions& options);

}  // namespace sph::studies
