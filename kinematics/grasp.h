#pragma once
// Grasping with a skeleton's arm (thesis 4.3.2.1): the hand put on a palm
// frame by the analytic 7-DOF arm IK (kinematics/arm_ik.h), reaching as far
// as it can toward a target out of reach.
//
// Grasp frame convention (docs/scene-format.md): x along the fingers, z out
// of the palm toward the object. A skeleton's hand is matched to it from its
// rest pose, taken as a T-pose with the palms down: the fingers along the
// wrist → hand offset, the palm normal world −Z.

#include <vector>

#include "core/geometry.h"
#include "kinematics/arm_skeleton.h"
#include "mocap/skeleton.h"

namespace eugene::kinematics {

// The rotation [hand rest frame ← grasp frame] of an arm.
core::Mat3 grasp_to_hand(const SkeletonArm& arm);

// The IK target [chain frame] for a palm frame in the world [m, world].
core::Transform hand_target(const SkeletonArm& arm, const mocap::Skeleton& skeleton, const mocap::Pose& pose,
                            const core::Transform& palm_world);

struct GraspResult {
  ArmIkStatus status = ArmIkStatus::kOk;
  double swivel = 0.0;  // [rad] used
  double error = 0.0;   // [m] palm position error after writing the pose
};

// Solves one arm for a palm frame [world] at the feasible swivel closest to
// `preferred_swivel` [rad] (or exactly `swivel` when `exact`), writes it into
// `pose` and measures the palm's position error.
GraspResult solve_grasp(const SkeletonArm& arm, const mocap::Skeleton& skeleton,
                        const core::Transform& palm_world, double preferred_swivel, mocap::Pose& pose,
                        bool exact = false);

// The same, preferring the swivel that keeps the elbow nearest where it was
// [m, world] (the previous frame's): continuity in space, which a swivel
// number alone cannot give when the chain frame turns between frames.
GraspResult follow_grasp(const SkeletonArm& arm, const mocap::Skeleton& skeleton,
                         const core::Transform& palm_world, const core::Vec3& previous_elbow,
                         mocap::Pose& pose);

}  // namespace eugene::kinematics
