#pragma once
// CSV, the one reader and writer: a header, then rows of numbers or text. Text is quoted RFC 4180
// style where it needs it (a comma, a double quote, a line break or a space in it; a quote inside
// doubled), and read back the same way. Tables are written atomically.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace sph::engine::io {

class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> columns) : columns_(std::move(columns)) {}
  void add_row(const std::vector<double>& values);
  void add_text_row(const std::vector<std::string>& cells);
  std::string text() const;
  void write(const std::filesystem::path& path) const;
  std::size_t rows() const { return rows_.size(); }

 private:
  std::vector<std::string> columns_;
  std::vector<std::string> rows_;
};

// One cell as written: quoted where it needs it.
std::string csv_cell(std::string_view text);
// One line of cells, joined by commas, each through csv_cell.
std::string csv_line(const std::vector<std::string>& cells);

// A CSV file read back: its header and its rows of cells. Empty lines and lines starting with '#'
// are skipped.
struct CsvRows {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  // The index of a header column; std::runtime_error naming it if there is none.
  std::size_t column(std::string_view name) const;
};
CsvRows parse_csv(std::string_view text);
// std::runtime_error naming the file if it cannot be read.
CsvRows read_csv(const std::filesystem::path& path);

}  // namespace sph::engine::io
