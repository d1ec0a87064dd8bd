#pragma once
// Every output file is written under a temporary name in its folder and renamed into place, so
// an interrupted run never leaves a truncated file behind.
#include <filesystem>
#include <string_view>

namespace sph::engine::io {

void write_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace sph::engine::io
