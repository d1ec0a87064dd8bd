#include "params_file.hpp"

#include <spdlog/fmt/fmt.h>

#include <sstream>
#include <toml++/toml.h>

namespace sph::scenarios {

nlohmann::json params_json(const ParamSet& params) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, value] : params.values()) {
    const ParamSpec* spec = value.spec;
    if (spec->type == ParamType::Choice || value.is_auto) j[name] = value.text;
    else if (spec->type == ParamType::Flag) j[name] = params.flag(name);
    else if (spec->type == ParamType::Integer) j[name] = params.integer(name);
    else j[name] = params.real(name);
  }
  return j;
}

// Doubles are printed in their shortest round-trip form (0.05, not 0.050000000000000003): toml++
// is compiled header-only with TOML_FLOAT_CHARCONV (CMakeLists.txt), since Debian's shared library
// has that std::to_chars path compiled out.
std::string params_toml(const ParamSet& params) {
  toml::table table;
  for (const auto& [name, value] : params.values()) {
    const ParamSpec* spec = value.spec;
    if (spec->type == ParamType::Choice || value.is_auto) table.insert(name, value.text);
    else if (spec->type == ParamType::Flag) table.insert(name, params.flag(name));
    else if (spec->type == ParamType::Integer) table.insert(name, params.integer(name));
    else table.insert(name, params.real(name));
  }
  std::ostringstream toml;
  toml << fmt::format("# sphdrop parameters of a run of scene {}, every value as used.\n"
                      "# Repeat it with: sphdrop run {} --config THIS_FILE\n", params.scene(), params.scene())
       << table << "\n";
  return toml.str();
}

}  // namespace sph::scenarios
