#pragma once
// The output folder of a run: an existing one is overwritten only when asked to.
#include <filesystem>

namespace sph::scenarios {

// Checks the output folder can be used (exists → needs force); creates nothing. Throws BadInput.
void check_output_folder(const std::filesystem::path& out, bool force);
// Creates (or, with force, empties) the output folder.
void prepare_output_folder(const std::filesystem::path& out, bool force);

}  // namespace sph::scenarios
