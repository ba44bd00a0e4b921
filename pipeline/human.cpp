#include "pipeline/human.h"

#include <utility>

#include "locomotion/locomotion.h"
#include "locomotion/naturalness.h"
#include "locomotion/quality.h"

namespace eugene::pipeline {

HumanActor::HumanActor(std::shared_ptr<const locomotion::MotionLibrary> library, ActorPlanning planning,
                       kinematics::SkeletonArm left, kinematics::SkeletonArm right, BodyModel body,
                       double gait_phase)
    : library_(std::move(library)),
      gait_phase_(gait_phase),
      planning_(std::move(planning)),
      left_arm_(std::move(left)),
      right_arm_(std::move(right)),
      body_(std::move(body)) {}

core::Result<std::unique_ptr<HumanActor>> HumanActor::make(
    std::shared_ptr<const locomotion::MotionLibrary> library, double fps, double gait_phase) {
  // Measured on the controller's own standing pose, which every library
  // has, rather than the file's rest pose, which need not be a person standing.
  auto standing = locomotion::standing_skeleton_pose(*library, fps);
  if (!standing) return std::unexpected(standing.error());
  const mocap::Pose& pose = *standing;
  ActorPlanning planning;
  auto reach = planning::ReachModel::from_skeleton(library->skeleton(), library->roles(), &pose);
  if (!reach) return std::unexpected(reach.error());
  planning.reach = *reach;
  planning.steering = planning::Steering::kForwardBezier;
  planning.curvature_bound = walking_curvature_bound(library->hull());
  planning.hull = library->hull();
  std::array<kinematics::SkeletonArm, 2> arms;
  for (auto side : {kinematics::ArmSide::kLeft, kinematics::ArmSide::kRight}) {
    auto arm = kinematics::make_skeleton_arm(library->skeleton(), library->roles(), side, {}, &pose);
    if (!arm) return std::unexpected(arm.error());
    arms[side == kinematics::ArmSide::kLeft ? 0 : 1] = std::move(*arm);
  }
  auto body = BodyModel::fit(library->skeleton(), library->roles(), pose);
  if (!body) return std::unexpected(body.error());
  return std::unique_ptr<HumanActor>(new HumanActor(std::move(library), std::move(planning),
                                                    std::move(arms[0]), std::move(arms[1]), std::move(*body),
                                                    gait_phase));
}

core::Result<ActorAnimation> HumanActor::animate(const locomotion::Trajectory& trajectory) const {
  locomotion::LocomotionSettings settings;
  settings.start_phase = gait_phase_;
  auto walked = locomotion::animate_locomotion(trajectory, *library_, settings);
  if (!walked) return std::unexpected(walked.error());
  ActorAnimation animation;
  animation.clip = walked->clip;
  animation.locomotion = std::move(*walked);
  return animation;
}

const kinematics::SkeletonArm* HumanActor::arm(scenes::Hand hand) const {
  return hand == scenes::Hand::kLeft ? &left_arm_ : &right_arm_;
}

ActorFigures HumanActor::figures(const ActorAnimation& animation,
                                 const locomotion::Trajectory& trajectory) const {
  const mocap::JointRoles& roles = library_->roles();
  ActorFigures figures;
  figures.path = locomotion::path_error(animation.clip, roles, trajectory);
  figures.continuity = locomotion::continuity(animation.clip);
  figures.self_contact = self_contact(body_, animation.clip);
  if (!animation.locomotion) return figures;
  const locomotion::LocomotionResult& walked = *animation.locomotion;
  const locomotion::JointContacts planted{walked.left_heel, walked.left_toe, walked.right_heel,
                                          walked.right_toe};
  ActorFigures::Feet feet;
  feet.skate = locomotion::foot_skate(animation.clip, roles, planted);
  feet.design_skate = locomotion::foot_skate(animation.clip, roles, walked.design_contacts);
  feet.contact_height_error =
      locomotion::contact_height(animation.clip, roles, planted, library_->ankle_rest_height(),
                                 library_->toe_rest_height())
          .max_abs_error_m;
  feet.gait = locomotion::gait_shape(animation.clip, roles, trajectory);
  feet.source_gait = locomotion::source_gait_shape(*library_, locomotion::median_walking_speed(trajectory));
  feet.floor_slide = locomotion::floor_slide(animation.clip, roles);
  feet.rest = locomotion::rest_poses(animation.clip, roles, trajectory);
  figures.feet = feet;
  figures.outside_hull_frames = walked.report.outside_hull_frames;
  figures.uncovered_hull_frames = walked.report.uncovered_frames;
  return figures;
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

}  // namespace eugene::pipeline
