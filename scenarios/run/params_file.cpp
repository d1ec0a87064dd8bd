#include "params_file.hpp"

#include <spdlog/fmt/fmt.h>

namespace sph::scenarios {

nlohmann::json params_json(const ParamSet& params) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, value] : params.values()) {
    const ParamSpec* spec = find_parameter(name);
    if (spec->type == ParamType::Choice || value == "auto") j[name] = value;
    else if (spec->type == ParamType::Flag) j[name] = value == "true";
    else if (spec->type == ParamType::Integer) j[name] = params.integer(name);
    else j[name] = params.real(name);
  }
  return j;
}

// Written with fmt, not toml++: toml++ 3.3 prints every double at 17 significant digits (0.05 as
// 0.050000000000000003), where fmt's shortest form reads back to the same double and to a person.
// (toml++'s std::to_chars path, TOML_FLOAT_CHARCONV, is compiled out of Debian's shared library.)
std::string params_toml(const ParamSet& params) {
  std::string toml = fmt::format("# sphdrop parameters of a run of scene {}, every value as used.\n"
                                 "# Repeat it with: sphdrop run {} --config THIS_FILE\n", params.scene(), params.scene());
  for (const auto& [name, value] : params.values()) {
    const ParamSpec* spec = find_parameter(name);
    if (spec->type == ParamType::Choice || value == "auto") toml += fmt::format("{} = \"{}\"\n", name, value);
    else toml += fmt::format("{} = {}\n", name, value);
  }
  return toml;
}

}  // namespace sph::scenarios
