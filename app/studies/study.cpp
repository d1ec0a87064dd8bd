#include "study.hpp"

namespace sph::app::studies {

nlohmann::json overrides_json(const Overrides& overrides) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& [key, value] : overrides) list.push_back({key, value});
  return list;
}

Overrides overrides_of(const nlohmann::json& spec) {
  Overrides overrides;
  for (const auto& pair : spec.at("overrides")) overrides.emplace_back(pair.at(0).get<std::string>(), pair.at(1).get<std::string>());
  return overrides;
}

Unit run_unit_spec(std::string name, const std::string& scene, int dim, const Overrides& overrides, nlohmann::json extra) {
  extra["scene"] = scene;
  extra["dim"] = dim;
  extra["overrides"] = overrides_json(overrides);
  return {std::move(name), std::move(extra)};
}

void Study::run(const StudyOptions& options, const Unit& unit) const {
  StudyOptions o = options;
  o.dim = unit.spec.at("dim").get<int>();
  run_case(o, unit.spec.at("scene").get<std::string>(), unit.name, overrides_of(unit.spec));
}

}  // namespace sph::app::studies
