// eugene plan: the planning stage alone — roadmap, path and trajectory of
// the reduced model, as JSON and optionally a top view (jobs/plan_job.h).

#include <cstdio>

#include "app/commands.h"
#include "app/job_options.h"
#include "jobs/builtin_scenes.h"
#include "jobs/plan_job.h"

namespace eugene::app {

core::Result<int> run_plan(const Argv& argv) {
  auto args = parse_args(argv, {"-o", "--png", "--roadmap", "--search-path", "--time-budget", "--seed"},
                         {"--quiet", "--json-progress", "--full-roadmap"});
  if (!args) return std::unexpected(args.error());
  const auto output = args->value("-o");
  if (args->positional.size() != 1 || !output) {
    return core::fail(core::ErrorCode::kUsage,
                      "usage: eugene plan SCENE [--roadmap FILE] [--search-path DIRS] [--time-budget S] "
                      "[--seed N] -o PLAN.json "
                      "[--png TOP.png]");
  }
  auto options = job_options(*args);
  if (!options) return std::unexpected(options.error());
  const std::filesystem::path scene = jobs::scene_file(args->positional[0]);
  // Before any work: outputs that cannot be written, or would replace an input.
  std::vector<std::string> outputs{*output};
  if (const auto png = args->value("--png")) outputs.push_back(*png);
  std::vector<std::filesystem::path> inputs{scene};
  if (options->roadmap) inputs.push_back(*options->roadmap);
  if (auto usable = check_output_files(outputs, inputs); !usable) return std::unexpected(usable.error());
  if (auto checked = jobs::check_inputs(scene, *options); !checked) return std::unexpected(checked.error());

  const Progress progress(*args);
  core::StageContext context(progress.listener());
  auto job = jobs::load_scene_job(scene, *options, context);
  if (!job) return std::unexpected(job.error());
  jobs::PlanFiles files{*output, std::nullopt};
  if (const auto png = args->value("--png")) files.top_png = *png;
  auto result = jobs::run_plan_job(*job, files, context);
  if (!result) return std::unexpected(result.error());
  const planning::PlanOutcome& outcome = result->outcome;
  if (!outcome.found) {
    std::fprintf(stderr, "eugene plan: no path: %s\n", outcome.reason.c_str());
    return 1;
  }
  if (!progress.quiet()) {
    const planning::TimedPath& timed = *result->timed;
    std::printf("path found: %zu waypoints, %.2f m; roadmap %d nodes (%s); %zu frames, %.2f s at %g fps\n",
                outcome.path.waypoints.size(), outcome.path.cost, outcome.roadmap.nodes,
                outcome.roadmap_note.c_str(), timed.frames.size(), timed.duration(), timed.fps);
    std::printf("learning %.3f s, path %.4f s, trajectory %.4f s -> %s\n",
                context.seconds("roadmap_learning"), context.seconds("path"), context.seconds("trajectory"),
                output->c_str());
  }
  return 0;
}

}  // namespace eugene::app
