#pragma once
// `sphdrop sweep table1`: the paper's Table 1. For each of its five Weber numbers (v0 from
// We = ρ v0² d0 / σ), one impact with the paper's ν' and a ν' calibrated to the experiment's φ_max;
// writes table1.csv and fits ν'(v0) with a parabola (the paper's Fig. 5).
#include "study.hpp"

namespace sph::app::studies {

// One unit a row (We8.28, ...): the run at the paper's ν' and the calibration, in its folder.
const Study& table1_study();

}  // namespace sph::app::studies
