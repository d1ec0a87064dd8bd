#pragma once
// The files of a planned study, in its folder DIR:
// - plan.json: the study, its options and its units (name, folder, spec), which `sphdrop unit`
//   and `sphdrop collect` read;
// - jobs.txt: one complete command a unit, `SPHDROP unit DIR NAME`, absolute paths throughout,
//   so that `parallel < DIR/jobs.txt` or any other runner runs the lines from anywhere;
// - slurm-array.sh: `sbatch DIR/slurm-array.sh` runs line SLURM_ARRAY_TASK_ID of jobs.txt per
//   array task, with --threads SLURM_CPUS_PER_TASK.
#include <filesystem>
#include <string>
#include <vector>

#include "study.hpp"

namespace sph::app::studies {

struct Plan {
  std::string study;            // Study::name()
  StudyOptions options;         // out: the plan's folder (absolute)
  std::vector<Unit> units;
  int threads_per_unit = 0;     // --threads of each job line; 0: none (the runner's default)
};

// Writes the three files into plan.options.out (which exists); `binary` is the sphdrop to call.
void write_plan(const Plan& plan, const std::filesystem::path& binary);

// Reads DIR/plan.json; BadInput when DIR holds none or it is not a plan. options.out is DIR.
Plan read_plan(const std::filesystem::path& dir);

// The absolute path of the running sphdrop binary.
std::filesystem::path this_binary();

}  // namespace sph::app::studies
