// The plan's files (app/studies/plan_files.cpp): plan.json reads back as written; every line of
// jobs.txt is a command the shell splits into the binary, `unit`, the folder and the unit's name,
// even where the folder holds a space and a quote; slurm-array.sh is an array of one task a unit.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/studies/plan_files.hpp"
#include "app/studies/table1.hpp"
#include "scenarios/parameters.hpp"

namespace fs = std::filesystem;
using namespace sph::app::studies;

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

Plan sample_plan(const fs::path& dir) {
  Plan plan;
  plan.study = table1_study().name();
  plan.options.out = dir;
  plan.options.dim = 2;
  plan.options.common = {{"dx", "0.2e-3"}, {"t_end", "1e-3"}};
  plan.options.arguments = {{"target_phi", 1.3}};
  plan.units = {run_unit_spec("a", "impact", 2, {{"nu_wall", "1e-2"}}), run_unit_spec("b b", "impact", 3, {}, {{"x", 1}})};
  plan.threads_per_unit = 3;
  return plan;
}
}  // namespace

TEST_CASE("plan files: plan.json reads back as written") {
  const fs::path dir = fs::temp_directory_path() / "sphdrop-plan-files";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Plan plan = sample_plan(dir);
  write_plan(plan, "/opt/sphdrop/bin/sphdrop");
  const Plan read = read_plan(dir);
  CHECK(read.study == "table1");
  CHECK(read.options.out == dir);
  CHECK(read.options.dim == 2);
  CHECK(read.options.common == plan.options.common);
  CHECK(read.options.arguments == plan.options.arguments);
  CHECK(read.threads_per_unit == 3);
  REQUIRE(read.units.size() == 2);
  CHECK(read.units[1].name == "b b");
  CHECK(read.units[1].spec == plan.units[1].spec);
  CHECK(overrides_of(read.units[0].spec) == Overrides{{"nu_wall", "1e-2"}});
  const std::string script = slurp(dir / "slurm-array.sh");
  CHECK(script.find("#SBATCH --array=1-2\n") != std::string::npos);
  CHECK(script.find("#SBATCH --cpus-per-task=3\n") != std::string::npos);
  CHECK(script.find("--threads ${SLURM_CPUS_PER_TASK") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("plan files: job lines split into the right words whatever the folder's name") {
  const fs::path dir = fs::temp_directory_path() / "sphdrop plan's files";
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_plan(sample_plan(dir), "/opt/sph drop/sphdrop");
  std::istringstream jobs(slurp(dir / "jobs.txt"));
  std::string line;
  REQUIRE(std::getline(jobs, line));
  // The shell's own word splitting of the first line, one word a line.
  const fs::path scratch = fs::temp_directory_path() / "sphdrop-plan-words";
  fs::create_directories(scratch);
  std::ofstream(scratch / "line") << line;
  const std::string command = "cd '" + scratch.string() + "' && bash -c 'eval \"set -- $(cat line)\"; printf \"%s\\n\" \"$@\"' > words";
  REQUIRE(std::system(command.c_str()) == 0);
  CHECK(slurp(scratch / "words") == "/opt/sph drop/sphdrop\nunit\n" + dir.string() + "\na\n--threads\n3\n");
  fs::remove_all(dir);
  fs::remove_all(scratch);
}

TEST_CASE("plan files: a folder without a plan is bad input") {
  const fs::path dir = fs::temp_directory_path() / "sphdrop-not-a-plan";
  fs::remove_all(dir);
  fs::create_directories(dir);
  CHECK_THROWS_WITH_AS(read_plan(dir), doctest::Contains("no plan.json there"), sph::scenarios::BadInput);
  std::ofstream(dir / "plan.json") << "{\"study\": \"table1\"}\n";
  CHECK_THROWS_WITH_AS(read_plan(dir), doctest::Contains("not a sphdrop plan"), sph::scenarios::BadInput);
  fs::remove_all(dir);
}
