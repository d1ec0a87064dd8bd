// Bad input (app/cli, scenarios/parameters.cpp): every case exits with code 2 and one line
// naming the parameter and what it accepts, and leaves no output folder behind.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "support/command.hpp"

using sph::test::sphdrop;

namespace {
struct BadCase {
  const char* args;      // after `sphdrop`; OUT is replaced by a fresh folder
  const char* message;   // a part of the one-line error
};

void check_rejected(const BadCase& c) {
  const auto out = sph::test::scratch_folder("bad");
  std::string args = c.args;
  if (const auto at = args.find("OUT"); at != std::string::npos) args.replace(at, 3, out.string());
  const auto r = sphdrop(args);
  CAPTURE(args);
  CAPTURE(r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find(c.message) != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') <= 2);  // one line (CLI11 adds a hint line)
  CHECK_FALSE(std::filesystem::exists(out));
}
}  // namespace

TEST_CASE("bad input: parameters") {
  const BadCase cases[] = {
      {"run impact --set dxx=1e-4 --out OUT", "unknown parameter 'dxx' (did you mean 'dx'?)"},
      {"run impact --set v=0.5 --out OUT", "unknown parameter 'v' (did you mean 'v0'?)"},
      {"run impact --set dx=-1e-4 --out OUT", "parameter dx = '-1e-4' is not valid: expected a value in (0, 1] m"},
      {"run impact --set cfl=fast --out OUT", "parameter cfl = 'fast' is not valid"},
      {"run impact --set steps=1.5 --out OUT", "parameter steps = '1.5' is not valid"},
      {"run impact --set kernel=gaussian --out OUT", "expected a value one of quintic-mod|cubic|wendland-c2|quintic-spline"},
      {"run impact --set tension_diagnostics=yes --out OUT", "expected a value true or false"},
      {"run impact --set v0=nan --out OUT", "parameter v0 = 'nan' is not valid"},
      {"run impact --set d0=inf --out OUT", "parameter d0 = 'inf' is not valid"},
      {"run impact --set gamma=0 --out OUT", "parameter gamma = '0' is not valid: expected a value in [1, 15]"},
      {"run impact --set nu=-1e-6 --out OUT", "parameter nu = '-1e-6' is not valid"},
      {"run impact --set dx --out OUT", "--set expects KEY=VALUE, got 'dx'"},
      {"run still-drop --set v0=1 --out OUT", "parameter v0 does not apply to scene still-drop"},
      {"run impact --set dx=0.5e-3 --out OUT", "parameter dx = 0.0005 m is too coarse for the drop"},
      {"run impact --set dx=1e-6 --out OUT", "parameter dx = 1e-06 m is too fine for the drop"},
      {"run impact --set c0=1 --out OUT", "parameter c0 = 1 m/s is too small for this flow"},
      {"run impact --set wall_layers=1 --out OUT", "parameter wall_layers = 1: the wall must be at least as deep"},
      {"run laplace --set tension_diagnostics=false --out OUT", "scene laplace needs rho~"},
      {"run lattice --set d0=1e-3 --out OUT", "the block must be at least 16 dx wide"},
      {"run impact --set delta_sph_form=fourtakas --out OUT",
       "parameter delta_sph_memory = 10 needs delta_sph_form = antuono"},
  };
  for (const auto& c : cases) check_rejected(c);
}

TEST_CASE("bad input: scenes, dimensions, files and options") {
  const auto config = std::filesystem::temp_directory_path() / "sphdrop-bad-config.toml";
  const auto unknown = std::filesystem::temp_directory_path() / "sphdrop-unknown-key.toml";
  std::ofstream(config) << "dx = [1, 2\n";
  std::ofstream(unknown) << "dx = 1e-4\nvelocity = 1.0\n";
  const std::string bad_config = "run impact --config " + config.string() + " --out OUT";
  const std::string unknown_key = "run impact --config " + unknown.string() + " --out OUT";
  const BadCase cases[] = {
      {"run waterfall --out OUT", "unknown scene 'waterfall' (scenes: impact"},
      {"run square --dim 3 --out OUT", "scene square does not support --dim 3"},
      {"run impact --dim 4 --out OUT", "--dim"},
      {"run impact --config /nonexistent/params.toml --out OUT", "--config /nonexistent/params.toml"},
      {bad_config.c_str(), "--config"},
      {unknown_key.c_str(), "unknown parameter 'velocity'"},
      {"run --resume /nonexistent --out OUT", "no checkpoint.bin there"},
      {"--threads 0 scenes", "--threads"},
      {"calibrate tension --sigma -1 --out OUT", "--sigma must be in (0, 10] N/m"},
      {"calibrate wall-viscosity --target-phi 20 --out OUT", "--target-phi must be in (0.5, 10)"},
      {"calibrate wall-viscosity --target-phi 20 --plan OUT", "--target-phi must be in (0.5, 10)"},
      {"study stability --set dxx=1e-4 --plan OUT", "unknown parameter 'dxx'"},
      {"sweep table1 --out /nonexistent/sphdrop --plan OUT", "--plan DIR is the plan's folder and its results': drop --out"},
      {"collect OUT", "no plan.json there (not a folder written by --plan DIR)"},
      {"unit OUT We8.28", "no plan.json there"},
  };
  for (const auto& c : cases) check_rejected(c);
  std::filesystem::remove(config);
  std::filesystem::remove(unknown);
}

TEST_CASE("bad input: an existing output folder is kept unless --force") {
  const auto out = sph::test::scratch_folder("exists");
  std::filesystem::create_directories(out);
  std::ofstream(out / "precious.txt") << "keep me\n";
  const auto r = sphdrop("run still-drop --dim 2 --set t_end=1e-5 --out " + out.string());
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("output folder " + out.string() + " exists") != std::string::npos);
  CHECK(std::filesystem::exists(out / "precious.txt"));
  const auto forced = sphdrop("run still-drop --dim 2 --quiet --set t_end=1e-5 --force --out " + out.string());
  CHECK(forced.exit_code == 0);
  CHECK_FALSE(std::filesystem::exists(out / "precious.txt"));
  CHECK(std::filesystem::exists(out / "summary.json"));
  std::filesystem::remove_all(out);
}
