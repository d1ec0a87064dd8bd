// Which unit folders hold a finished result (app/studies/unit_runner.cpp): a summary.json that
// is whole and not an interrupted run's; a folder without one, or with one that does not parse,
// is redone when its unit runs again.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "app/studies/unit_runner.hpp"

namespace fs = std::filesystem;

TEST_CASE("unit runner: a unit is finished when its folder holds a whole, uninterrupted summary") {
  const fs::path dir = fs::temp_directory_path() / "sphdrop-unit-finished";
  fs::remove_all(dir);
  CHECK_FALSE(sph::app::studies::unit_finished(dir));  // never started
  fs::create_directories(dir / "paper_nu");
  std::ofstream(dir / "paper_nu" / "summary.json") << "{\"checksum\": \"0\"}\n";
  CHECK_FALSE(sph::app::studies::unit_finished(dir));  // killed between its runs
  std::ofstream(dir / "summary.json") << "{\"steps\": 10, \"interrupted\": \"at step 10\"}\n";
  CHECK_FALSE(sph::app::studies::unit_finished(dir));  // stopped by SIGINT
  std::ofstream(dir / "summary.json") << "{\"steps\": 1";
  CHECK_FALSE(sph::app::studies::unit_finished(dir));  // not JSON (never written so by sphdrop)
  std::ofstream(dir / "summary.json") << "{\"steps\": 10, \"failure\": \"NaN\"}\n";
  CHECK(sph::app::studies::unit_finished(dir));  // failed: finished, and collect names it
  std::ofstream(dir / "summary.json") << "{\"steps\": 10}\n";
  CHECK(sph::app::studies::unit_finished(dir));
  fs::remove_all(dir);
}
