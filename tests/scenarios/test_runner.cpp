// The runner's memory check (scenarios/runner.cpp): `run --dry-run` prints the estimate and runs
// nothing; a run whose estimate exceeds the memory available is refused with exit 2 before it
// allocates its simulation.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <regex>

#include "support/command.hpp"

using namespace sph::test;

namespace {
// The first number matched by `pattern`'s group in the dry run's text.
double number(const std::string& text, const std::string& pattern) {
  std::smatch m;
  REQUIRE(std::regex_search(text, m, std::regex(pattern)));
  return std::stod(m[1]);
}
}  // namespace

TEST_CASE("run --dry-run prints particles, list entries and memory of the 3D impact at dx = 15 um, and writes nothing") {
  const auto out = scratch_folder("dry-run");
  const auto r = sphdrop("run impact --set dx=15e-6 --dry-run --out " + out.string());
  REQUIRE(r.exit_code == 0);
  // The drop holds about (π/6)(d0/dx)³ = 1.61 million particles of spacing 15 µm.
  const double fluid = number(r.out, "particles: [0-9]+ \\(([0-9]+) fluid");
  CHECK(fluid > 1.45e6);
  CHECK(fluid < 1.75e6);
  // The cohesion runs on the cluster list, so a fluid row holds the pressure kernel's ball of
  // 4.3 dx (list radius) only, and the clusters a pair for every 64 of the cohesion's 1766.
  CHECK(number(r.out, "a fluid row ([0-9]+)") == 332);
  CHECK(number(r.out, "of them ([0-9]+) within") == 332);
  CHECK(number(r.out, "cluster pairs: ([0-9.e+]+)") == doctest::Approx(fluid * 1766.1 / 64).epsilon(1e-3));  // printed to 4 digits
  // Entries: 4 bytes each, twice (the list and its build workspace): over 4.2 GB for 1.6 million
  // fluid particles' rows alone.
  CHECK(number(r.out, "([0-9.]+) GB in all") > 4.2);
  CHECK(r.out.find("available: ") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("a run that cannot fit in the memory available is refused with exit 2, its estimate and nothing written") {
  const auto out = scratch_folder("too-big");
  ::setenv("SPHDROP_MEMORY_LIMIT", "1e5", 1);  // 100 kB: less than any scene's estimate
  const auto r = sphdrop("run still-drop --dim 2 --quiet --out " + out.string());
  ::unsetenv("SPHDROP_MEMORY_LIMIT");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("the run would need about") != std::string::npos);
  CHECK(r.err.find("0.00 GB is available") != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);  // one line
  CHECK_FALSE(std::filesystem::exists(out));
  // The same run within the limit runs.
  const auto fits = sphdrop("run still-drop --dim 2 --quiet --set t_end=1e-5 --out " + out.string());
  CHECK(fits.exit_code == 0);
  std::filesystem::remove_all(out);
}
