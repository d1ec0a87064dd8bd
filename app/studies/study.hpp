#pragma once
// A study as independent units of work, so that one machine, GNU parallel or a Slurm array can run
// them: (a) `units` lists them (one `sphdrop run`, or one calibration of one row, each), (b) `run`
// runs one into its own folder, whose summary.json it writes last, (c) `collect` turns the units'
// results into the study's tables, fits and plots. The direct command, `--plan` and `collect` are
// these three put together differently (unit_runner.hpp), so they give the same answer.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "study_runner.hpp"

namespace sph::app::studies {

struct Unit {
  std::string name;     // its folder under the study's; unique in the study
  nlohmann::json spec;  // what `run` and `collect` need of it (plan.json carries it)
};

struct UnitResult {
  Unit unit;
  std::filesystem::path folder;
  nlohmann::json summary;  // folder/summary.json, finished
};

class Study {
 public:
  virtual ~Study() = default;
  // The name plan.json records and `sphdrop collect` looks the study up by.
  virtual std::string name() const = 0;
  // The scene whose parameters the user's --set is checked against before anything runs.
  virtual std::string scene() const { return "impact"; }
  // (a) The units; throws BadInput for the study's own arguments out of range.
  virtual std::vector<Unit> units(const StudyOptions& options) const = 0;
  // (b) Runs one unit into `folder` (the study's out / unit.name, absent or emptied); ends with
  // folder/summary.json. The default runs a unit made by `run_unit_spec`: one run of a scene.
  virtual void run(const StudyOptions& options, const Unit& unit) const;
  // Whether a finished unit failed (and so cannot enter the tables): by default, a run that
  // stopped on a numerical failure. Studies that tabulate failures as outcomes say no.
  virtual bool failed(const nlohmann::json& summary) const { return summary.contains("failure"); }
  // (c) The tables, fits and plots into options.out, from every unit's result in plan order;
  // the command's exit code.
  virtual int collect(const StudyOptions& options, const std::vector<UnitResult>& results) const = 0;
};

// A unit that is one run of `scene` in `dim` with `overrides` (after the user's --set); `extra`
// adds the study's own fields to its spec.
Unit run_unit_spec(std::string name, const std::string& scene, int dim, const Overrides& overrides,
                   nlohmann::json extra = nlohmann::json::object());
Overrides overrides_of(const nlohmann::json& spec);  // the "overrides" of a spec
nlohmann::json overrides_json(const Overrides& overrides);

// Every study the CLI offers, by name (plan.json's "study"); nullptr for an unknown name.
const Study* find_study(const std::string& name);

}  // namespace sph::app::studies
