#include "jobs/scene_job.h"

#include <cstdio>

#include "core/files.h"
#include "core/hash.h"
#include "planning/roadmap_file.h"
#include "scenes/scene_loader.h"

namespace eugene::jobs {

core::Result<void> check_inputs(const std::filesystem::path& scene_file, const JobOptions& options) {
  if (!options.roadmap) return {};
  // --roadmap is read and rewritten, so it must be a roadmap.
  if (auto usable = planning::check_roadmap_target(*options.roadmap); !usable) return usable;
  return core::check_not_input(*options.roadmap, scene_file, "scene file");
}

core::Result<SceneJob> load_scene_job(const std::filesystem::path& scene_file, const JobOptions& options,
                                      core::StageContext& context) {
  if (auto checked = check_inputs(scene_file, options); !checked) return std::unexpected(checked.error());
  scenes::SceneLoadOptions load;
  load.search_path = options.search_path;
  auto scene = scenes::load_scene(scene_file, load);
  if (!scene) return std::unexpected(scene.error());
  if (options.time_budget) {
    if (!(*options.time_budget > 0))
      return core::fail(core::ErrorCode::kUsage, "--time-budget must be positive");
    scene->planning.time_budget = *options.time_budget;
  }
  if (options.seed) scene->seed = *options.seed;
  context.progress("scene", scene->name + ", " + std::to_string(scene->environment.size()) + " bodies, " +
                                std::to_string(scene->actors.size()) + " actor(s)");
  auto cast = pipeline::load_cast(*scene);
  if (!cast) return std::unexpected(cast.error());
  auto model = pipeline::reduced_model(*scene, *cast);
  if (!model) return std::unexpected(model.error());
  SceneJob job{std::move(*scene), {}, std::move(*cast), std::move(*model), {}};
  if (auto text = core::read_file(scene_file, std::size_t{64} << 20)) {
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(core::fnv1a(*text)));
    job.scene_hash = hex;
  }
  job.planner = pipeline::planner_settings(job.scene, job.cast);
  if (options.roadmap) job.planner.roadmap_file = *options.roadmap;
  // One query needs the roadmap only until it joins start and goal; a roadmap
  // meant for many queries is grown to the Visibility PRM's stop rule.
  job.planner.learn_until_connected = !options.full_roadmap;
  return job;
}

}  // namespace eugene::jobs
