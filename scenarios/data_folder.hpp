#pragma once
// sphdrop's run-time data: the calibration tables (calibrations/), the experiment's tables
// (experiment/) and the plot scripts (plots/). CMake lays them out in share/sphdrop: beside the
// binary in the build tree (build/sphdrop reads build/share/sphdrop) and under the prefix once
// installed (PREFIX/bin/sphdrop reads PREFIX/share/sphdrop). Nothing here reads the source tree.
#include <filesystem>

namespace sph::scenarios {

// The first of EXE_DIR/share/sphdrop and EXE_DIR/../share/sphdrop that holds calibrations/, where
// EXE_DIR is the running binary's folder; std::runtime_error naming both if neither does.
std::filesystem::path data_folder();

}  // namespace sph::scenarios
