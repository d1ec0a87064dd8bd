#include "atomic_file.hpp"

#include <unistd.h>

#include <fstream>
#include <stdexcept>

namespace sph::engine::io {

void write_atomically(const std::filesystem::path& path, std::string_view content) {
  const auto temporary = path.parent_path() / ("." + path.filename().string() + ".tmp" + std::to_string(::getpid()));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
  }
  std::filesystem::rename(temporary, path);
}

}  // namespace sph::engine::io
