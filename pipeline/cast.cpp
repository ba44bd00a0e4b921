#include "pipeline/cast.h"

#include <algorithm>
#include <map>

#include "locomotion/locomotion.h"

namespace eugene::pipeline {

core::Result<Cast> load_cast(const scenes::Scene& scene, const locomotion::MotionLibrarySettings& settings) {
  Cast cast;
  std::map<std::filesystem::path, std::shared_ptr<const locomotion::MotionLibrary>> loaded;
  for (const scenes::Actor& actor : scene.actors) {
    auto& library = loaded[actor.motion_library];
    if (!library) {
      auto built = locomotion::MotionLibrary::load(actor.motion_library, settings);
      if (!built) return std::unexpected(built.error());
      library = std::make_shared<const locomotion::MotionLibrary>(std::move(*built));
    }
    CastMember member;
    member.library = library;
    // Measured on the controller's own standing pose, which every library
    // has, rather than the file's rest pose, which need not be a person standing.
    locomotion::Trajectory still;
    still.fps = scene.fps;
    still.samples.resize(2);
    auto standing = locomotion::animate_locomotion(still, *library);
    if (!standing) return std::unexpected(standing.error());
    auto reach = planning::ReachModel::from_skeleton(library->skeleton(), library->roles(),
                                                     &standing->clip.frames.front());
    if (!reach) return std::unexpected(reach.error());
    member.reach = *reach;
    for (auto side : {kinematics::ArmSide::kLeft, kinematics::ArmSide::kRight}) {
      auto arm = kinematics::make_skeleton_arm(library->skeleton(), library->roles(), side, {},
                                               &standing->clip.frames.front());
      if (!arm) return std::unexpected(arm.error());
      (side == kinematics::ArmSide::kLeft ? member.left_arm : member.right_arm) = std::move(*arm);
    }
    cast.actors.push_back(std::move(member));
  }
  // The non-rigid link at the task's ends: a carrier that cannot hold the
  // object where it starts or must end makes the task unusable as written.
  auto model = planning::ReducedModel::make(scene, reach_models(cast));
  if (!model) return std::unexpected(model.error());
  for (const auto& [label, q] : {std::pair{"start", model->start()}, std::pair{"goal", model->goal()}}) {
    if (auto broken = model->link_break(q)) {
      return core::bad_input(scene.file.string(), scene.object.line,
                             std::string("object: ") + label + ": " + broken->describe(scene));
    }
  }
  return cast;
}

double walking_curvature_bound(const locomotion::VelocityHull& hull, double min_speed) {
  // The feasible speed range shrinks as κ grows (ω = κ v sweeps toward the
  // hull's turning edge); bisection on "still offers min_speed".
  auto offers = [&](double kappa) {
    auto range = hull.speed_range_for_curvature(kappa);
    auto mirrored = hull.speed_range_for_curvature(-kappa);
    return range && mirrored && range->hi >= min_speed && mirrored->hi >= min_speed;
  };
  if (!offers(0.0)) return 0.0;
  double lo = 0.0, hi = 20.0;
  if (offers(hi)) return hi;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (offers(mid) ? lo : hi) = mid;
  }
  return lo;
}

planning::PlannerSettings planner_settings(const scenes::Scene& scene, const Cast& cast) {
  planning::PlannerSettings settings;
  double kappa = settings.path.kappa_max;
  for (const CastMember& member : cast.actors) {
    kappa = std::min(kappa, walking_curvature_bound(member.library->hull()));
  }
  settings.path.kappa_max = kappa;
  settings.path.resolution = scene.planning.resolution;
  return settings;
}

planning::TimingSettings timing_settings(const scenes::Scene& scene, const Cast& cast) {
  planning::TimingSettings settings;
  settings.fps = scene.fps;
  for (const CastMember& member : cast.actors) settings.hulls.push_back(member.library->hull());
  return settings;
}

std::vector<planning::ReachModel> reach_models(const Cast& cast) {
  std::vector<planning::ReachModel> reach;
  for (const CastMember& member : cast.actors) reach.push_back(member.reach);
  return reach;
}

}  // namespace eugene::pipeline
