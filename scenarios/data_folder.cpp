#include "data_folder.hpp"

#include <spdlog/fmt/fmt.h>

#include <stdexcept>

namespace sph::scenarios {

std::filesystem::path data_folder() {
  namespace fs = std::filesystem;
  const fs::path exe_dir = fs::read_symlink("/proc/self/exe").parent_path();
  const fs::path beside = exe_dir / "share" / "sphdrop", above = exe_dir.parent_path() / "share" / "sphdrop";
  for (const auto& candidate : {beside, above})
    if (fs::is_directory(candidate / "calibrations")) return candidate;
  throw std::runtime_error(fmt::format("sphdrop's data folder is missing: neither {} nor {} holds calibrations/ "
                                       "(build with cmake, or install with cmake --install)",
                                       beside.string(), above.string()));
}

}  // namespace sph::scenarios
