#pragma once
// The calibration tables, tension_calibration.csv (tension.hpp) and
// wall_viscosity_calibration.csv (wall_calibration.hpp), read at run time: the user's folder
// first, then the shipped one (data_folder()/calibrations), so that a user's row overrides the
// shipped row of the same configuration and the shipped rows fill in the rest. The user's folder
// is --calibrations DIR, else $SPHDROP_CALIBRATIONS, else $XDG_CONFIG_HOME/sphdrop/calibrations
// (~/.config/sphdrop/calibrations); `sphdrop calibrate ... --write` writes there.
#include <filesystem>
#include <string>
#include <vector>

namespace sph::scenarios {

// --calibrations DIR: the user's folder for this process (empty: the environment's).
void set_user_calibrations(const std::filesystem::path& folder);
std::filesystem::path user_calibrations();

// The rows of table `file` (a CSV file name), the user's before the shipped, header checked
// against `columns` (the leading columns every row must have); std::runtime_error for a table
// that is missing from the shipped folder or has other columns.
std::vector<std::vector<std::string>> calibration_rows(const std::string& file, const std::vector<std::string>& columns);

// Stores `row` (cells) in the user's copy of table `file`, replacing the rows whose first `key`
// cells equal the row's (the same configuration); a new user table starts with the shipped
// header. Returns the file written.
std::filesystem::path write_calibration_row(const std::string& file, const std::vector<std::string>& row,
                                            std::size_t key);

}  // namespace sph::scenarios
