#pragma once
// The cast of a scene: each actor's motion library (loaded once per folder),
// the reach model measured from its skeleton and its arms for the grasp IK,
// and the planner settings that follow from them (curvature bound from the
// velocity hull). What `eugene plan` and `eugene animate` both need before
// the first stage runs.

#include <memory>
#include <vector>

#include "core/error.h"
#include "mocap/motion_library.h"
#include "pipeline/planner.h"
#include "pipeline/reach.h"
#include "pipeline/timing.h"
#include "retarget/arm_skeleton.h"
#include "scenes/scene.h"

namespace eugene::pipeline {

struct CastMember {
  std::shared_ptr<const mocap::MotionLibrary> library;  // shared by actors of one folder
  ReachModel reach;
  retarget::SkeletonArm left_arm, right_arm;
  const retarget::SkeletonArm& arm(scenes::Hand hand) const {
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
core::Result<Cast> load_cast(const scenes::Scene& scene, const mocap::MotionLibrarySettings& settings = {});

// [1/m] the sharpest curvature an actor may be planned to walk: the largest
// κ at which its hull still offers a speed of at least min_speed [m/s].
double walking_curvature_bound(const mocap::VelocityHull& hull, double min_speed = 0.5);

// Planner settings for the cast: the smallest curvature bound over the
// actors, the scene's resolution.
PlannerSettings planner_settings(const scenes::Scene& scene, const Cast& cast);
// Timing settings at the scene's frame rate within every actor's hull.
TimingSettings timing_settings(const scenes::Scene& scene, const Cast& cast);
std::vector<ReachModel> reach_models(const Cast& cast);

}  // namespace eugene::pipeline
