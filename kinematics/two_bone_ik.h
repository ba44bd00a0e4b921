#pragma once
// Analytic two-bone IK (hip–knee–ankle) for foot locking.
//
// DESIGN §2 puts IK solvers in retarget/, but mocap may not use retarget and
// foot locking belongs to the locomotion controller, so the leg solver lives
// here; retarget/ can call it.
//
// The chain is three points: root (hip), mid (knee), end (ankle). The solver
// keeps both bone lengths, puts the end on the target (or, when the target is
// out of reach, at full extension / full fold along the root→target line:
// bones are never stretched), and puts the mid joint in the plane through
// root, target and `pole`, on the pole's side. Passing the unlocked knee as
// the pole keeps the knee direction the animation had.

#include "core/geometry.h"

namespace eugene::kinematics {

struct TwoBoneIkSolution {
  // World-frame rotations to pre-multiply onto the current world rotations:
  // upper bone (and everything below it) about the root, lower bone (and
  // everything below it) in total, i.e. new_lower_world = lower * old_lower_world.
  core::Quat upper = core::Quat::Identity();
  core::Quat lower = core::Quat::Identity();
  core::Vec3 mid = core::Vec3::Zero();  // [m, world] new mid joint position
  core::Vec3 end = core::Vec3::Zero();  // [m, world] new end joint position
  bool clamped = false;                 // target farther than the reach (or nearer than |l1 - l2|)
};

// All points [m, world]. Degenerate input (zero-length bone) returns identity
// rotations and the input positions with clamped = true.
TwoBoneIkSolution solve_two_bone_ik(const core::Vec3& root, const core::Vec3& mid, const core::Vec3& end,
                                    const core::Vec3& target, const core::Vec3& pole);

}  // namespace eugene::kinematics
