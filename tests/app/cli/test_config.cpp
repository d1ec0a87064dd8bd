// Configuration (app/cli/commands.cpp, scenarios/run/params_file.cpp): a run's params.toml holds every
// parameter as used, so `sphdrop run SCENE --config OUT/params.toml` repeats it to the same
// checksum; --set overrides the file.
#include <doctest/doctest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "support/command.hpp"

namespace {
nlohmann::json summary_of(const std::filesystem::path& out) {
  std::ifstream in(out / "summary.json");
  return nlohmann::json::parse(in);
}
}  // namespace

TEST_CASE("params.toml repeats a run to the same checksum, and --set overrides it") {
  const auto first = sph::test::scratch_folder("config-a"), second = sph::test::scratch_folder("config-b"),
             third = sph::test::scratch_folder("config-c");
  REQUIRE(sph::test::sphdrop("run drop-on-wall --dim 2 --quiet --set t_end=3e-4 --set adhesion=0.2 --set k=auto --out " +
                             first.string()).exit_code == 0);
  const auto a = summary_of(first);
  REQUIRE(sph::test::sphdrop("run drop-on-wall --dim 2 --quiet --config " + (first / "params.toml").string() +
                             " --out " + second.string()).exit_code == 0);
  const auto b = summary_of(second);
  CHECK(a["checksum"] == b["checksum"]);
  CHECK(a["params"] == b["params"]);
  // Every resolved value is explicit in the file: c0 and k are numbers, not "auto".
  CHECK(a["params"]["c0"].is_number());
  CHECK(a["params"]["k"].is_number());
  REQUIRE(sph::test::sphdrop("run drop-on-wall --dim 2 --quiet --config " + (first / "params.toml").string() +
                             " --set adhesion=0 --out " + third.string()).exit_code == 0);
  const auto c = summary_of(third);
  CHECK(c["params"]["adhesion"].get<double>() == 0.0);
  CHECK(c["checksum"] != a["checksum"]);
  for (const auto& f : {first, second, third}) std::filesystem::remove_all(f);
}
