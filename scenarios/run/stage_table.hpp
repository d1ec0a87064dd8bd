#pragma once
// The stages' times: stages.json and the table printed at the end of a run.
#include <nlohmann/json.hpp>

#include "engine/task_graph.hpp"

namespace sph::scenarios {

// {"stages": [{"name", "seconds", "calls", "share"}, ...], "total_stage_seconds"}
nlohmann::json stages_json(const engine::TaskGraph& graph);
void print_stage_table(const nlohmann::json& stages, double wall_time);

}  // namespace sph::scenarios
