#include "csv.hpp"

#include <spdlog/fmt/fmt.h>

#include <stdexcept>

#include "atomic_file.hpp"

namespace sph::engine::io {

void CsvTable::add_row(const std::vector<double>& values) {
  std::vector<std::string> cells;
  for (double v : values) cells.push_back(fmt::format("{:.10g}", v));
  add_text_row(cells);
}

void CsvTable::add_text_row(const std::vector<std::string>& cells) {
  if (cells.size() != columns_.size()) throw std::logic_error("CSV row has the wrong number of cells");
  std::string line;
  for (std::size_t c = 0; c < cells.size(); ++c) line += (c ? "," : "") + cells[c];
  rows_.push_back(std::move(line));
}

std::string CsvTable::text() const {
  std::string out;
  for (std::size_t c = 0; c < columns_.size(); ++c) out += (c ? "," : "") + columns_[c];
  out += "\n";
  for (const auto& r : rows_) out += r + "\n";
  return out;
}

void CsvTable::write(const std::filesystem::path& path) const { write_atomically(path, text()); }

}  // namespace sph::engine::io
