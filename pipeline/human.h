#pragma once
// The human actor (thesis chapter 4): walks with the locomotion controller
// on a motion library (forward-only Bézier steering, its curvature bound from
// the library's velocity hull), holds with its skeleton's arms through the
// analytic arm IK, and is checked by tuning as capsules fitted to its
// skeleton.

#include <memory>

#include "pipeline/actor.h"

namespace eugene::pipeline {

class HumanActor : public Actor {
 public:
  // Reach, arms and body measured on the library's standing pose; walks
  // starting at `gait_phase` [0, 1) of its cycle.
  static core::Result<std::unique_ptr<HumanActor>> make(
      std::shared_ptr<const locomotion::MotionLibrary> library, double fps, double gait_phase = 0.0);

  const ActorPlanning& planning() const override { return planning_; }
  core::Result<ActorAnimation> animate(const locomotion::Trajectory& trajectory) const override;
  const kinematics::SkeletonArm* arm(scenes::Hand hand) const override;
  const BodyModel& body() const override { return body_; }
  const mocap::JointRoles& roles() const override { return library_->roles(); }
  ActorFigures figures(const ActorAnimation& animation,
                       const locomotion::Trajectory& trajectory) const override;

 private:
  HumanActor(std::shared_ptr<const locomotion::MotionLibrary> library, ActorPlanning planning,
             kinematics::SkeletonArm left, kinematics::SkeletonArm right, BodyModel body, double gait_phase);
  std::shared_ptr<const locomotion::MotionLibrary> library_;
  double gait_phase_;
  ActorPlanning planning_;
  kinematics::SkeletonArm left_arm_, right_arm_;
  BodyModel body_;
};

// [1/m] the sharpest curvature a walker may be planned: the largest κ at
// which its hull still offers a speed of at least min_speed [m/s].
double walking_curvature_bound(const locomotion::VelocityHull& hull, double min_speed = 0.5);

}  // namespace eugene::pipeline
