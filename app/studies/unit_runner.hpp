#pragma once
// The three ways to run a Study (study.hpp), sharing one unit runner and one collector:
// - directly: the plan into the study's folder, every unit in turn, then collect;
// - `--plan DIR`: the plan only (plan_files.hpp), for GNU parallel, Slurm or any runner;
// - `sphdrop unit DIR NAME` runs one unit of a plan, `sphdrop collect DIR` collects.
// A unit whose folder holds a finished summary.json is skipped when it is run again, so a plan
// that was killed half-way is finished by running it again; a folder without one (a unit killed
// mid-way) is emptied and redone. A unit that failed keeps its summary (with "failure"): it is
// skipped too, and named by collect; delete its folder to redo it.
#include <filesystem>
#include <string>

#include "study.hpp"

namespace sph::app::studies {

// The folder holds a finished result: a summary.json that is not an interrupted run's. Every
// file is written atomically and summary.json last, so this never sees a partial result.
bool unit_finished(const std::filesystem::path& folder);

// The direct command: the study's folder (new, or emptied with options.force) becomes a plan
// whose units run here one after the other; then collect. Throws on a failed unit.
int run_study(const Study& study, const StudyOptions& options);

// `--plan DIR` (options.out): writes the plan into a new or empty folder (or, with force, an
// emptied one); `threads_per_unit` > 0 adds --threads to each job line.
int plan_study(const Study& study, const StudyOptions& options, int threads_per_unit);

// `sphdrop unit DIR NAME`: runs unit NAME of the plan in DIR unless it is finished. 0 when the
// unit holds a result, 1 when it failed. `options` gives threads and quiet.
int run_plan_unit(const std::filesystem::path& dir, const std::string& name, const StudyOptions& options);

// `sphdrop collect DIR`: the study's tables from its finished units; BadInput naming the units
// missing or failed.
int collect_plan(const std::filesystem::path& dir);

}  // namespace sph::app::studies
