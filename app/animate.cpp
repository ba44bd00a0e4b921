// eugene animate: the whole pipeline on one scene, into one output folder
// (jobs/shot.h). The folder is built under a temporary name beside DIR and
// renamed into place at the end, so DIR holds either a complete run or,
// after a failed one, only report.json saying which stage failed and why.

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "app/commands.h"
#include "app/job_options.h"
#include "core/output_folder.h"
#include "exporters/fbx_export.h"
#include "jobs/builtin_scenes.h"
#include "jobs/shot.h"

namespace eugene::app {
namespace {

namespace fs = std::filesystem;

// Whether `file` lies in `dir` (absolute, normal) or below it.
bool inside(const fs::path& file, const fs::path& dir) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(file, ec).lexically_normal();
  const auto [d, f] = std::mismatch(dir.begin(), dir.end(), absolute.begin(), absolute.end());
  return !ec && d == dir.end();
}

}  // namespace

core::Result<int> run_animate(const Argv& argv) {
  auto args = parse_args(argv, {"-o", "--roadmap", "--search-path", "--time-budget", "--seed", "--format"},
                         {"--quiet", "--json-progress", "--full-roadmap"});
  if (!args) return std::unexpected(args.error());
  const auto output = args->value("-o");
  if (args->positional.size() > 1 || !output) {
    return core::fail(core::ErrorCode::kUsage,
                      "usage: eugene animate [SCENE] -o DIR [--format glb,fbx,bvh] [--roadmap FILE] "
                      "[--search-path DIRS] [--time-budget S] [--seed N] [--quiet] "
                      "[--json-progress] [--full-roadmap]");
  }
  auto formats = jobs::parse_formats(args->value("--format").value_or("glb,bvh"));
  if (!formats) return std::unexpected(formats.error());
  auto options = job_options(*args);
  if (!options) return std::unexpected(options.error());
  // Before any work: a missing converter must not cost a whole run.
  if (const std::string missing = formats->fbx ? exporters::fbx_export_missing() : ""; !missing.empty())
    return core::fail(core::ErrorCode::kUsage, missing);
  // Before any work: a folder that is not ours is refused, not discovered
  // after a whole run.
  auto folder = core::OutputFolder::claim(*output);
  if (!folder) return std::unexpected(folder.error());
  if (options->roadmap && inside(*options->roadmap, folder->dir())) {
    return core::fail(core::ErrorCode::kUsage,
                      "is inside the output folder, which each run replaces: keep the roadmap beside it",
                      options->roadmap->string());
  }
  const fs::path scene = jobs::scene_file(args->positional.empty() ? "mariachi" : args->positional[0]);
  if (inside(scene, folder->dir())) {
    return core::fail(core::ErrorCode::kUsage,
                      "is inside the output folder, which the run replaces: keep scenes out of it",
                      scene.string());
  }
  if (auto checked = jobs::check_inputs(scene, *options); !checked) return std::unexpected(checked.error());

  const Progress progress(*args);
  core::StageContext context(progress.listener());
  std::optional<jobs::SceneJob> job;
  {
    // Reading the scene and the motion libraries (BVH parsing, gait analysis,
    // the velocity space): before the thesis' stages, so reported apart.
    const auto timer = context.time("scene_and_library_load");
    auto loaded = jobs::load_scene_job(scene, *options, context);
    if (!loaded) return std::unexpected(loaded.error());
    job.emplace(std::move(*loaded));
  }
  auto run = jobs::run_shot(*job, *formats, *folder, context);
  if (!run) return std::unexpected(run.error());

  for (const std::string& warning : run->warnings)
    std::fprintf(stderr, "eugene animate: warning: %s\n", warning.c_str());
  if (!run->ok) {
    std::fprintf(stderr, "eugene animate: %s failed: %s\n", run->failed_stage.c_str(), run->reason.c_str());
    return 1;
  }
  if (!progress.quiet()) {
    const auto s = [&](const char* row) { return context.seconds(row); };
    std::printf("%s: %zu frames at %g fps in %d tr%s; residual collisions %d -> %d; outputs in %s\n",
                job->scene.name.c_str(), run->timed.frames.size(), job->scene.fps, run->tries,
                run->tries == 1 ? "y" : "ies", run->tuning.colliding_frames_before,
                run->tuning.colliding_frames_after, output->c_str());
    std::printf(
        "roadmap load %.4f s, learning %.3f s (%s), path %.4f s, trajectory %.4f s, locomotion %.4f s, "
        "manipulation %.4f s, residual collisions %.4f s, export %.4f s\n",
        s("roadmap_load"), s("roadmap_learning"), run->plan.roadmap_note.c_str(), s("path"), s("trajectory"),
        s("locomotion"), s("manipulation"), s("residual_collisions"), s("export"));
  }
  return 0;
}

}  // namespace eugene::app
