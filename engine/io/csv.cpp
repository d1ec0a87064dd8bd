#include "csv.hpp"

#include <spdlog/fmt/fmt.h>

#include <fstream>
#include <iterator>
#include <stdexcept>

#include "atomic_file.hpp"

namespace sph::engine::io {

std::string csv_cell(std::string_view text) {
  if (text.find_first_of(",\"\n\r ") == std::string_view::npos) return std::string(text);
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string csv_line(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t c = 0; c < cells.size(); ++c) line += (c ? "," : "") + csv_cell(cells[c]);
  return line;
}

void CsvTable::add_row(const std::vector<double>& values) {
  std::vector<std::string> cells;
  for (double v : values) cells.push_back(fmt::format("{:.10g}", v));
  add_text_row(cells);
}

void CsvTable::add_text_row(const std::vector<std::string>& cells) {
  if (cells.size() != columns_.size()) throw std::logic_error("CSV row has the wrong number of cells");
  rows_.push_back(csv_line(cells));
}

std::string CsvTable::text() const {
  std::string out = csv_line(columns_) + "\n";
  for (const auto& r : rows_) out += r + "\n";
  return out;
}

void CsvTable::write(const std::filesystem::path& path) const { write_atomically(path, text()); }

std::size_t CsvRows::column(std::string_view name) const {
  for (std::size_t c = 0; c < header.size(); ++c)
    if (header[c] == name) return c;
  throw std::runtime_error(fmt::format("CSV has no column {}", name));
}

namespace {
// The cells of the line starting at text[pos]; pos ends past its line break.
std::vector<std::string> parse_line(std::string_view text, std::size_t& pos) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (; pos < text.size(); ++pos) {
    const char c = text[pos];
    if (quoted) {
      if (c != '"') cells.back() += c;
      else if (pos + 1 < text.size() && text[pos + 1] == '"') cells.back() += '"', ++pos;
      else quoted = false;
    } else if (c == '"') quoted = true;
    else if (c == ',') cells.emplace_back();
    else if (c == '\n') break;
    else if (c != '\r') cells.back() += c;
  }
  ++pos;
  return cells;
}
}  // namespace

CsvRows parse_csv(std::string_view text) {
  CsvRows table;
  bool header = true;
  for (std::size_t pos = 0; pos < text.size();) {
    if (text[pos] == '\n' || text[pos] == '#') {
      pos = std::min(text.find('\n', pos), text.size()) + 1;
      continue;
    }
    auto cells = parse_line(text, pos);
    if (header) table.header = std::move(cells), header = false;
    else table.rows.push_back(std::move(cells));
  }
  return table;
}

CsvRows read_csv(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("cannot read {}", path.string()));
  const std::string text(std::istreambuf_iterator<char>(in), {});
  return parse_csv(text);
}

}  // namespace sph::engine::io
