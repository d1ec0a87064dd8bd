// params.toml (scenarios/run/params_file.cpp), written through toml++: every value typed, each
// double in its shortest form that reads back to the same double.
#include <doctest/doctest.h>

#include <toml++/toml.h>

#include "scenarios/run/params_file.hpp"

TEST_CASE("params.toml: typed values, doubles in their shortest round-trip form") {
  sph::scenarios::ParamSet params("impact");
  params.define("dx", "1e-4");
  params.define("c0", "0.05");
  params.define("steps", "300");
  params.define("kernel", "quintic-mod");
  params.define("tension_diagnostics", "true");
  params.define("nu_wall", "auto");
  params.set("c0", "16.298295808991149");
  const std::string text = sph::scenarios::params_toml(params);
  CAPTURE(text);
  // toml++'s std::to_chars printer: 1e-4 as 1e-04, not 0.00010000000000000000479.
  CHECK(text.find("dx = 1e-04\n") != std::string::npos);
  const toml::table table = toml::parse(text);
  CHECK(table["dx"].value<double>() == 1e-4);
  CHECK(table["c0"].value<double>() == 16.298295808991149);  // exact, from the 16 digits written
  CHECK(table["c0"].is_floating_point());
  CHECK(table["steps"].value<long>() == 300);
  CHECK(table["steps"].is_integer());
  CHECK(table["kernel"].value<std::string>() == "quintic-mod");
  CHECK(table["tension_diagnostics"].value<bool>() == true);
  CHECK(table["nu_wall"].value<std::string>() == "auto");
}
