#pragma once
// The fixed joints above the pelvis (in the Bandai Namco files a static root
// sits above it): the pelvis carries the motion, and a pose whose pelvis is
// given in the world — the cycle layout's rotation relative to the path, the
// controller's place on the trajectory — becomes the pelvis joint's locals
// through them.

#include <vector>

#include "core/geometry.h"
#include "mocap/skeleton.h"

namespace eugene::locomotion {

struct PelvisAncestry {
  std::vector<int> joints;               // root first, down to the pelvis's parent
  std::vector<core::Vec3> translations;  // [m, parent frame] their fixed locals
  std::vector<core::Quat> rotations;
  core::Transform above = core::Transform::Identity();  // [m] the pelvis's parent in the world
  core::Quat above_rotation = core::Quat::Identity();

  // The ancestors of `pelvis` with their locals in `reference`.
  static PelvisAncestry of(const mocap::Skeleton& skeleton, int pelvis, const mocap::Pose& reference);

  // Sets the ancestors' locals in `pose` and the pelvis's from its world
  // rotation and position [m, world].
  void place(mocap::Pose& pose, int pelvis, const core::Quat& world_rotation,
             const core::Vec3& world_position) const;
};

}  // namespace eugene::locomotion
