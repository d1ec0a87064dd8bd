#pragma once
// A run's parameters as it used them: as JSON values (numbers, strings, booleans) for the summary,
// and as the TOML file (params.toml) that repeats the run.
#include <nlohmann/json.hpp>
#include <string>

#include "scenarios/parameters.hpp"

namespace sph::scenarios {

nlohmann::json params_json(const ParamSet& params);
std::string params_toml(const ParamSet& params);

}  // namespace sph::scenarios
