// The CSV reader and writer (engine/io/csv.cpp): quoting where a cell needs it, read back to the
// same cells.
#include <doctest/doctest.h>

#include "engine/io/csv.hpp"

using namespace sph::engine::io;

TEST_CASE("text with a comma, a quote or a space is quoted with a quote doubled, and plain text and numbers are not") {
  CHECK(csv_cell("stable") == "stable");
  CHECK(csv_cell("1.5e-06") == "1.5e-06");
  CHECK(csv_cell("unstable: clumped") == "\"unstable: clumped\"");
  CHECK(csv_cell("a,b") == "\"a,b\"");
  CHECK(csv_cell("say \"hi\"") == "\"say \"\"hi\"\"\"");
  CHECK(csv_line({"x", "a,b", ""}) == "x,\"a,b\",");
}

TEST_CASE("a table written reads back to the same header and cells") {
  CsvTable table({"case", "phi", "outcome"});
  table.add_text_row({"impact, 45 degrees", "1.402", "unstable: \"clumped\""});
  table.add_row({1.0, 2.5, 3.0});
  const CsvRows rows = parse_csv(table.text());
  CHECK(rows.header == std::vector<std::string>{"case", "phi", "outcome"});
  REQUIRE(rows.rows.size() == 2);
  CHECK(rows.rows[0] == std::vector<std::string>{"impact, 45 degrees", "1.402", "unstable: \"clumped\""});
  CHECK(rows.rows[1] == std::vector<std::string>{"1", "2.5", "3"});
  CHECK(rows.column("outcome") == 2);
  CHECK_THROWS_WITH(rows.column("nu"), "CSV has no column nu");
}

TEST_CASE("empty lines, comment lines and CRLF line ends are read as the writer means them") {
  const CsvRows rows = parse_csv("a,b\r\n# a comment\n\n1,2\r\n3,\"x\ny\"\n");
  REQUIRE(rows.rows.size() == 2);
  CHECK(rows.header == std::vector<std::string>{"a", "b"});
  CHECK(rows.rows[0] == std::vector<std::string>{"1", "2"});
  CHECK(rows.rows[1] == std::vector<std::string>{"3", "x\ny"});
}
