#include "study_commands.hpp"

#include "app/studies/study.hpp"
#include "app/studies/unit_runner.hpp"
#include "scenarios/parameters.hpp"

namespace sph::app::cli {

int study_command(const CommonOptions& options, const std::string& name, const std::string& folder,
                  nlohmann::json arguments) {
  const studies::Study* study = studies::find_study(name);
  if (!study) throw std::logic_error("no study " + name);
  if (!options.plan.empty() && !options.out.empty())
    throw scenarios::BadInput("--plan DIR is the plan's folder and its results': drop --out");
  studies::StudyOptions study_options = cli::study_options(options, folder, study->scene());
  study_options.arguments = std::move(arguments);
  if (options.plan.empty()) return studies::run_study(*study, study_options);
  study_options.out = options.plan;
  return studies::plan_study(*study, study_options, options.threads_given ? options.threads : 0);
}

int unit_command(const CommonOptions& options, const std::string& dir, const std::string& name) {
  studies::StudyOptions study_options;
  study_options.threads = options.threads;
  study_options.quiet = options.quiet;
  return studies::run_plan_unit(dir, name, study_options);
}

int collect_command(const std::string& dir) { return studies::collect_plan(dir); }

}  // namespace sph::app::cli
