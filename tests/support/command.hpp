#pragma once
// Running the sphdrop binary from a test: exit code, stdout and stderr.
#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace sph::test {

struct CommandResult {
  int exit_code;
  std::string out, err;
};

// Runs `build/sphdrop ARGS` (the shell parses ARGS), capturing both streams.
inline CommandResult sphdrop(const std::string& args) {
  const auto dir = std::filesystem::temp_directory_path() / ("sphdrop-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto out = dir / "stdout", err = dir / "stderr";
  const std::string command = std::string(SPHDROP_BINARY) + " " + args + " > '" + out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(command.c_str());
  auto slurp = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  CommandResult r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  std::filesystem::remove_all(dir);
  return r;
}

// A fresh, not yet existing, folder name for a run's outputs.
inline std::filesystem::path scratch_folder(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / ("sphdrop-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  return p;
}

// Runs `build/sphdrop ARGS --quiet --out DIR` into a scratch folder, requires exit 0, and returns
// the run's summary.json (the folder is removed).
inline nlohmann::json run_summary(const std::string& args, const std::string& name) {
  const auto out = scratch_folder(name);
  const auto r = sphdrop(args + " --quiet --out " + out.string());
  REQUIRE(r.exit_code == 0);
  std::ifstream in(out / "summary.json");
  auto summary = nlohmann::json::parse(in);
  std::filesystem::remove_all(out);
  return summary;
}

}  // namespace sph::test
