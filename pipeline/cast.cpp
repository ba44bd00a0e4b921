#include "pipeline/cast.h"

#include <algorithm>

namespace eugene::pipeline {

core::Result<Cast> load_cast(const scenes::Scene& scene, const locomotion::MotionLibrarySettings& settings) {
  Cast cast;
  LibraryCache libraries;
  for (const scenes::Actor& actor : scene.actors) {
    auto made = make_actor(actor, scene.fps, libraries, settings);
    if (!made) return std::unexpected(made.error());
    cast.actors.push_back(std::move(*made));
  }
  return cast;
}

core::Result<std::shared_ptr<const planning::ReducedModel>> reduced_model(const scenes::Scene& scene,
                                                                          const Cast& cast) {
  auto model = planning::ReducedModel::make(scene, reach_models(cast));
  if (!model) return std::unexpected(model.error());
  // The non-rigid link at the task's ends.
  for (const auto& [label, q] :
       {std::pair{"start", (*model)->start()}, std::pair{"goal", (*model)->goal()}}) {
    if (auto broken = (*model)->link_break(q)) {
      return core::bad_input(scene.file.string(), scene.object.line,
                             std::string("object: ") + label + ": " + broken->describe(scene));
    }
  }
  return model;
}

planning::PlannerSettings planner_settings(const scenes::Scene& scene, const Cast& cast) {
  planning::PlannerSettings settings;
  double kappa = settings.path.kappa_max;
  for (const auto& actor : cast.actors) {
    kappa = std::min(kappa, actor->planning().curvature_bound);
    settings.path.steering.push_back(actor->planning().steering);
  }
  settings.path.kappa_max = kappa;
  settings.path.resolution = scene.planning.resolution;
  return settings;
}

planning::TimingSettings timing_settings(const scenes::Scene& scene, const Cast& cast) {
  planning::TimingSettings settings;
  settings.fps = scene.fps;
  settings.end_hold = kEndHold;
  for (const auto& actor : cast.actors) settings.hulls.push_back(actor->planning().hull);
  return settings;
}

std::vector<planning::ReachModel> reach_models(const Cast& cast) {
  std::vector<planning::ReachModel> reach;
  for (const auto& actor : cast.actors) reach.push_back(actor->planning().reach);
  return reach;
}

}  // namespace eugene::pipeline
