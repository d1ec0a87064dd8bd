#pragma once
// The multi-run commands (sweep, study, calibrate) run directly or, with --plan DIR, planned for
// another runner; `unit` runs one planned unit, `collect` gathers a plan's results.
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"

namespace sph::app::cli {

// Runs study `name` (studies::find_study) with the common options and its own `arguments`;
// with options.plan set, writes its plan there instead. `folder` is the default output folder
// under out/.
int study_command(const CommonOptions& options, const std::string& name, const std::string& folder,
                  nlohmann::json arguments);

// `sphdrop unit DIR NAME` (hidden; the lines of DIR/jobs.txt call it).
int unit_command(const CommonOptions& options, const std::string& dir, const std::string& name);

// `sphdrop collect DIR`.
int collect_command(const std::string& dir);

}  // namespace sph::app::cli
