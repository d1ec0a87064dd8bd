#include "stage_table.hpp"

#include <spdlog/fmt/fmt.h>

namespace sph::scenarios {

nlohmann::json stages_json(const engine::TaskGraph& graph) {
  double total = 0.0;
  for (const auto& t : graph.times()) total += t.seconds;
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& t : graph.times())
    stages.push_back({{"name", t.name}, {"seconds", t.seconds}, {"calls", t.calls},
                      {"share", total > 0 ? t.seconds / total : 0.0}});
  return {{"stages", stages}, {"total_stage_seconds", total}};
}

void print_stage_table(const nlohmann::json& stages, double wall_time) {
  std::string table = fmt::format("{:<20} {:>10} {:>9} {:>7}\n", "stage", "seconds", "calls", "share");
  for (const auto& s : stages["stages"])
    table += fmt::format("{:<20} {:>10.3f} {:>9} {:>6.1f}%\n", s["name"].get<std::string>(),
                         s["seconds"].get<double>(), s["calls"].get<std::size_t>(), 100.0 * s["share"].get<double>());
  table += fmt::format("(stage times overlap where stages run concurrently; wall time of the run {:.3f} s)", wall_time);
  fmt::print("{}\n", table);
}

}  // namespace sph::scenarios
