#include "adhesion.hpp"

#include <spdlog/fmt/fmt.h>

#include "engine/io/atomic_file.hpp"
#include "engine/io/csv.hpp"

namespace sph::app::studies {

namespace {
const char* const strengths[] = {"0", "0.3", "1"};

// One unit a strength.
class Adhesion final : public Study {
 public:
  std::string name() const override { return "adhesion"; }

  std::vector<Unit> units(const StudyOptions& options) const override {
    std::vector<Unit> units;
    for (const char* strength : strengths)
      units.push_back(run_unit_spec(fmt::format("adhesion_{}", strength), "impact", options.dim,
                                    {{"adhesion", strength}, {"t_end", "20e-3"}, {"run_until", "liftoff"}},
                                    {{"adhesion", strength}}));
    return units;
  }

  int collect(const StudyOptions& options, const std::vector<UnitResult>& results) const override {
    engine::io::CsvTable table({"adhesion", "phi_max", "t_phi_max_ms", "contact_time_ms", "liftoff_velocity_m_per_s",
                                "restitution", "final_com_height_m", "wall_time_s"});
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& [unit, folder, s] : results) {
      const std::string strength = unit.spec["adhesion"].get<std::string>();
      const auto& impact = s["impact"];
      const bool left = s["contact_time_ms"].is_number();
      const auto rebound = impact.contains("rebound") ? impact["rebound"] : nlohmann::json::object();
      auto cell = [](const nlohmann::json& v) { return v.is_number() ? format_number(v.get<double>()) : std::string("-"); };
      table.add_text_row({strength, cell(s["phi_max"]), cell(s["t_phi_max_ms"]), cell(s["contact_time_ms"]),
                          cell(rebound.value("com_vertical_velocity_at_liftoff_m_per_s", nlohmann::json())),
                          cell(rebound.value("restitution", nlohmann::json())),
                          cell(rebound.value("final_com_height_m", nlohmann::json())), cell(s["wall_time_s"])});
      rows.push_back({{"adhesion", strength}, {"contact_time_ms", s["contact_time_ms"]}, {"left_the_wall", left},
                      {"rebound", rebound}, {"phi_max", s["phi_max"]}});
    }
    table.write(options.out / "adhesion.csv");
    engine::io::write_atomically(options.out / "summary.json", nlohmann::json{{"runs", rows}}.dump(2) + "\n");
    fmt::print("{}", table.text());
    return 0;
  }
};
}  // namespace

const Study& adhesion_study() {
  static const Adhesion study;
  return study;
}

}  // namespace sph::app::studies
