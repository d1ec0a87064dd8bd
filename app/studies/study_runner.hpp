#pragma once
// What every study and sweep shares: running one case of a named scene with parameter overrides
// into its own subfolder, and the folder and CSV conventions.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace sph::app::studies {

using Overrides = std::vector<std::pair<std::string, std::string>>;

struct StudyOptions {
  std::filesystem::path out;  // the study's folder
  int dim = 3;
  Overrides common;           // the user's --set, applied to every case
  bool force = false;
  bool quiet = false;
  int threads = 0;
  std::filesystem::path calibrations;  // the user's calibration folder (absolute), if --calibrations gave one
  nlohmann::json arguments = nlohmann::json::object();  // the study's own (study.hpp's list)
};

struct CaseResult {
  int exit_code;
  nlohmann::json summary;
  std::filesystem::path folder;
};

// Runs `scene` with the study's common overrides, then `overrides`, into out/<name>.
CaseResult run_case(const StudyOptions& options, const std::string& scene, const std::string& name,
                    const Overrides& overrides);

// Validates the user's overrides against `scene` before any case runs (BadInput).
void check_overrides(const StudyOptions& options, const std::string& scene);

// Runs `script` (a file in app/plots/, installed in the data folder) with the system Python on `args`; logs and carries on if
// it fails (plots are a convenience: the CSV is the result).
void make_plot(const std::string& script, const std::vector<std::string>& args);

std::string format_number(double value);

// Today's date, YYYY-MM-DD (UTC), for calibration tables.
std::string today();

}  // namespace sph::app::studies
