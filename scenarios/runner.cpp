#include "runner.hpp"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include "engine/memory_estimate.hpp"
#include "engine/stages/guards.hpp"
#include "run/interrupt.hpp"
#include "run/run_loop.hpp"
#include "writers/checkpoint_writer.hpp"
#include "writers/frames_writer.hpp"
#include "writers/progress_writer.hpp"
#include "writers/summary_writer.hpp"

namespace sph::scenarios {

namespace {
// The scene's updaters (every step) and analyzers (every sample_every), then the run's writers:
// frames, progress, checkpoints, and the summary at the end. The same operations whatever the
// run's options, so that a checkpoint resumes under other ones (--quiet, --checkpoint-every).
template <int D>
void schedule_operations(Schedule<D>& schedule, SceneSetup<D>& setup, const ParamSet& params, const RunOptions& options,
                         const RunClock& clock, const RunEnd& end, RunResult& result) {
  for (auto& updater : setup.updaters) schedule.add(std::move(updater), Trigger::every_step());
  for (auto& analyzer : setup.analyzers) schedule.add(std::move(analyzer), Trigger::periodic(setup.sample_every));
  if (setup.frame_every > 0)
    schedule.add(std::make_unique<FramesWriter<D>>(options.out), Trigger::periodic(setup.frame_every));
  schedule.add(std::make_unique<ProgressWriter<D>>(clock, options.quiet, setup.t_end, setup.steps), Trigger::every_step());
  schedule.add(std::make_unique<CheckpointWriter<D>>(options.out, params, schedule, clock, end),
               options.checkpoint_every > 0 ? Trigger::periodic(options.checkpoint_every, options.checkpoint_every)
                                            : Trigger::at_end());
  const SummaryContext context{options.out, options.quiet, options.threads,
                               setup.particles.count(engine::Kind::Fluid), setup.particles.count(engine::Kind::Wall)};
  schedule.add(std::make_unique<SummaryWriter<D>>(context, params, schedule, clock, end, result.summary),
               Trigger::at_end());
}

// A fresh run (`checkpoint` null) relaxes the scene's drops first; a resumed one takes its state
// from the checkpoint.
template <int D>
RunResult run_setup(SceneSetup<D> setup, const ParamSet& params, const RunOptions& options,
                    const std::string* checkpoint) {
  if (!checkpoint) relax_drops<D>(setup.particles, setup.relaxations);
  RunResult result;
  RunEnd end;
  RunClock clock;
  Schedule<D> schedule;
  schedule_operations<D>(schedule, setup, params, options, clock, end, result);
  engine::Simulation<D> sim(std::move(setup.particles), setup.model);
  if (setup.nan_step) sim.inject_nan_at_step(setup.nan_step);
  if (checkpoint) clock.continue_from(read_checkpoint<D>(*checkpoint, sim, schedule));
  else prepare_output_folder(options.out, options.force);

  const InterruptGuard guard;
  try {
    end.how = run_loop<D>(sim, schedule, {setup.t_end, setup.steps}, !checkpoint, interrupt_requested);
  } catch (const engine::NumericalFailure& failure) {
    end = {RunEnd::How::Failed, failure.what()};
    spdlog::error("{}", failure.what());
  }
  schedule.finish(sim);
  result.exit_code = end.how == RunEnd::How::Failed ? 3 : end.how == RunEnd::How::Interrupted ? 1 : 0;
  return result;
}

template <int D>
SceneSetup<D> build(const Scene& scene, ParamSet& params) {
  if constexpr (D == 2) return scene.build2(params);
  else return scene.build3(params);
}

template <int D>
RunResult run_fresh(const Scene& scene, ParamSet& params, const RunOptions& options) {
  SceneSetup<D> setup = build<D>(scene, params);
  const engine::MemoryEstimate estimate = engine::estimate_memory<D>(
      setup.particles.count(engine::Kind::Fluid), setup.particles.count(engine::Kind::Wall), setup.model);
  const auto available = engine::available_memory();
  if (options.dry_run) {
    fmt::print("{}", engine::describe(estimate, available));
    return {};
  }
  if (available && estimate.total_bytes() > *available)
    throw BadInput(fmt::format("the run would need about {:.2f} GB and {:.2f} GB is available: choose a coarser dx "
                               "(`sphdrop run {} --dry-run` prints the estimate; SPHDROP_MEMORY_LIMIT sets the limit)",
                               estimate.total_bytes() / 1e9, *available / 1e9, params.scene()));
  return run_setup<D>(std::move(setup), params, options, nullptr);
}
}  // namespace

RunResult run_scene(const Scene& scene, ParamSet& params, const RunOptions& options) {
  if (!options.dry_run) check_output_folder(options.out, options.force);
  return options.dim == 2 ? run_fresh<2>(scene, params, options) : run_fresh<3>(scene, params, options);
}

RunResult resume_scene(const Scene& scene, ParamSet& params, const RunOptions& options, const std::string& checkpoint) {
  // The scene is rebuilt for its model and operations; its particles are replaced by the
  // checkpoint's, so its drops are not relaxed.
  if (options.dim == 2) return run_setup<2>(build<2>(scene, params), params, options, &checkpoint);
  return run_setup<3>(build<3>(scene, params), params, options, &checkpoint);
}

}  // namespace sph::scenarios
