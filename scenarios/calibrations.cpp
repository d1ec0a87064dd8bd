#include "calibrations.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "data_folder.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/csv.hpp"

namespace sph::scenarios {

namespace fs = std::filesystem;

namespace {
fs::path& chosen_folder() {
  static fs::path folder;
  return folder;
}

std::string environment(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}

void check_header(const engine::io::CsvRows& table, const fs::path& path, const std::vector<std::string>& columns) {
  if (table.header.size() < columns.size() || !std::equal(columns.begin(), columns.end(), table.header.begin()))
    throw std::runtime_error(fmt::format("{}: the header must start with {}", path.string(), fmt::join(columns, ",")));
}
}  // namespace

void set_user_calibrations(const fs::path& folder) { chosen_folder() = folder; }

fs::path user_calibrations() {
  if (!chosen_folder().empty()) return chosen_folder();
  if (const auto env = environment("SPHDROP_CALIBRATIONS"); !env.empty()) return env;
  if (const auto xdg = environment("XDG_CONFIG_HOME"); !xdg.empty()) return fs::path(xdg) / "sphdrop" / "calibrations";
  return fs::path(environment("HOME")) / ".config" / "sphdrop" / "calibrations";
}

std::vector<std::vector<std::string>> calibration_rows(const std::string& file, const std::vector<std::string>& columns) {
  std::vector<std::vector<std::string>> rows;
  const fs::path user = user_calibrations() / file, shipped = data_folder() / "calibrations" / file;
  for (const auto& path : {user, shipped}) {
    if (path == user && !fs::exists(path)) continue;
    const engine::io::CsvRows table = engine::io::read_csv(path);
    check_header(table, path, columns);
    for (const auto& row : table.rows)
      if (row.size() >= columns.size()) rows.push_back(row);
  }
  return rows;
}

fs::path write_calibration_row(const std::string& file, const std::vector<std::string>& row, std::size_t key) {
  const fs::path path = user_calibrations() / file;
  const engine::io::CsvRows table = engine::io::read_csv(fs::exists(path) ? path : data_folder() / "calibrations" / file);
  if (table.header.size() != row.size())
    throw std::logic_error(fmt::format("{}: a row of {} cells for {} columns", file, row.size(), table.header.size()));
  std::string text = engine::io::csv_line(table.header) + "\n";
  if (fs::exists(path))
    for (const auto& r : table.rows)
      if (r.size() < key || !std::equal(row.begin(), row.begin() + key, r.begin())) text += engine::io::csv_line(r) + "\n";
  fs::create_directories(path.parent_path());
  engine::io::write_atomically(path, text + engine::io::csv_line(row) + "\n");
  return path;
}

}  // namespace sph::scenarios
