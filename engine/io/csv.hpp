#pragma once
// A small CSV table: a header, then rows of numbers (or text), written atomically.
#include <filesystem>
#include <string>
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

}  // namespace sph::engine::io
