#pragma once
// The cast of a scene: each actor's motion library (loaded once per folder),
// the reach model measured from its skeleton and its arms for the grasp IK,
// and the planner settings that follow from them (curvature bound from the
// velocity hull). What `eugene plan` and `eugene animate` both need before
// the first stage runs.

#include <memory>
#include <vector>

#include "core/error.h"
#include "kinematics/arm_skeleton.h"
#include "locomotion/motion_library.h"
#include "planning/planner.h"
#include "planning/reach.h"
#include "planning/timing.h"
#include "scenes/scene.h"

namespace eugene::pipeline {

struct CastMember {
  std::shared_ptr<const locomotion::MotionLibrary> library;  // shared by actors of one folder
  planning::ReachModel reach;
  kinematics::SkeletonArm left_arm, right_arm;
  const kinematics::SkeletonArm& arm(scenes::Hand hand) const {
    return hand == scenes::Hand::kLeft ? left_arm : right_arm;
  }
};

struct Cast {
  std::vector<CastMember> actors;  // scene order
};

// Loads every actor's library and measures its reach and arms. Fails with the
// library's own error (kBadInput naming the clip) or, with the scene file
// and the object's line, when the object cannot be reached by a carrier at
// its start or goal.
core::Result<Cast> load_cast(const scenes::Scene& scene,
                             const locomotion::MotionLibrarySettings& settings = {});

// [1/m] the sharpest curvature an actor may be planned to walk: the largest
// κ at which its hull still offers a speed of at least min_speed [m/s].
double walking_curvature_bound(const locomotion::VelocityHull& hull, double min_speed = 0.5);

// planning::Planner settings for the cast: the smallest curvature bound over the
// actors, the scene's resolution.
planning::PlannerSettings planner_settings(const scenes::Scene& scene, const Cast& cast);
// Timing settings at the scene's frame rate within every actor's hull.
planning::TimingSettings timing_settings(const scenes::Scene& scene, const Cast& cast);
std::vector<planning::ReachModel> reach_models(const Cast& cast);

}  // namespace eugene::pipeline
