#include "output_folder.hpp"

#include <spdlog/fmt/fmt.h>

#include "scenarios/parameters.hpp"

namespace sph::scenarios {

namespace fs = std::filesystem;

void check_output_folder(const fs::path& out, bool force) {
  if (fs::exists(out) && !force)
    throw BadInput(fmt::format("output folder {} exists: choose another --out or pass --force to overwrite it", out.string()));
}

void prepare_output_folder(const fs::path& out, bool force) {
  if (force && fs::exists(out)) fs::remove_all(out);
  fs::create_directories(out);
}

}  // namespace sph::scenarios
