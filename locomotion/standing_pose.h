#pragma once
// The pose a walker stops in and starts from: a person standing, both feet
// flat on the floor under the hips, legs nearly straight. No gait sample is
// that: in every double support of a walk the trailing heel is already up,
// and a stop frozen there stands on tiptoe. The upper body is a captured
// sample's; the legs are solved onto the floor.

#include <vector>

#include "core/geometry.h"
#include "locomotion/pelvis_ancestry.h"
#include "mocap/roles.h"
#include "mocap/skeleton.h"

namespace eugene::locomotion {

struct StandingPoseInput {
  // The captured sample, in the cycle layout (LibraryCycle): local rotations
  // per joint, the pelvis's slot its world rotation relative to the path
  // frame (x forward, y left, z up), and the pelvis height [m].
  std::vector<core::Quat> rotations;
  std::vector<core::Vec3> translations;  // [m, parent frame] per joint
  double pelvis_height = 0.0;
  PelvisAncestry ancestry;                      // MotionLibrary::pelvis_ancestry()
  double ankle_height = 0.0, toe_height = 0.0;  // [m] where a planted ankle and toe sit
};

struct StandingPose {
  std::vector<core::Quat> rotations;  // the cycle layout, as the input
  double pelvis_height = 0.0;         // [m]
};

// Of a leg's length, how far the standing legs extend: straight, not locked.
inline constexpr double kStandingReach = 0.995;
// [m] the least the ankles stand apart: under the hips, but a skeleton with
// hips close together (the Bandai Namco files' are 13 cm apart) still stands
// on a base.
inline constexpr double kStandingWidth = 0.17;

StandingPose make_standing_pose(const mocap::Skeleton& skeleton, const mocap::JointRoles& roles,
                                const StandingPoseInput& input);

}  // namespace eugene::locomotion
