#pragma once
// Closed-form inverse kinematics of the Universal Robots family of 6R arms
// (UR3/5/10/e and alike): joints 2, 3 and 4 parallel, joint 1 perpendicular
// to them, joint 5 perpendicular to them and meeting joint 4, joint 6 meeting
// joint 5 (DESIGN §4 "Manipulation": 6-DOF robot arms use a closed form).
//
// The arm is given by its joint axes at the zero configuration (a product of
// exponentials), not by Denavit–Hartenberg parameters, so a URDF chain maps
// onto it without a convention to match. With W the point where axes 5 and 6
// meet (fixed in the tool frame) and n the direction of axes 2–4:
//  1. q1: W's offset along n from axis 1 is a constant of the arm, which gives
//     a·cos q1 + b·sin q1 = h (shoulder left / right);
//  2. q5: the tool's axis 6 seen along n depends on q1 and q5 alone (rotations
//     about n leave n fixed): one more sinusoid (wrist up / down);
//  3. q6: the rotation about axis 6 that brings n back (a Paden–Kahan
//     subproblem 1); free at the wrist singularity, where the previous q6 is
//     kept;
//  4. q2 + q3 + q4 from the remaining rotation about n, and q2, q3 from the
//     planar two-link problem of the point where axes 4 and 5 meet (law of
//     cosines: elbow up / down), q4 the remainder.
// Up to 8 solutions; each angle is taken modulo 2π to the value within its
// limits nearest a reference configuration.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/geometry.h"

namespace eugene::kinematics {

using SixJoints = std::array<double, 6>;  // [rad], joint 1 (base) first

struct SixRArm {
  std::array<core::Vec3, 6> axis;   // unit direction of each joint axis at zero [base frame]
  std::array<core::Vec3, 6> point;  // a point of each joint axis at zero [m, base frame]
  core::Transform tool_at_zero = core::Transform::Identity();  // tool frame at zero [m, base frame]
  SixJoints lower{}, upper{};  // [rad], lower ≤ upper; a span of 2π or more is a full turn
};

class SixRIk {
 public:
  // kBadInput with the first property of the family the arm lacks (axes not
  // parallel or not meeting within 1e-6 m / 1e-6 rad), naming the joints.
  static core::Result<SixRIk> make(const SixRArm& arm);

  // Every solution within the limits, at most 8, each angle the value nearest
  // `reference` [rad]; none when the pose is out of reach. `target` is the tool
  // frame [m, base frame].
  std::vector<SixJoints> solve_all(const core::Transform& target, const SixJoints& reference = {}) const;

  // The solution nearest `previous` (sum of squared angle differences), for
  // following a path; nullopt when out of reach or beyond the limits.
  std::optional<SixJoints> solve_nearest(const core::Transform& target, const SixJoints& previous) const;

  // The tool frame for a configuration [m, base frame]: the arm's own forward
  // kinematics (product of exponentials).
  core::Transform forward(const SixJoints& q) const;

  const SixRArm& arm() const { return arm_; }

 private:
  SixRArm arm_;
  core::Vec3 n_;                           // direction of axes 2–4
  std::array<double, 3> sign_{};           // axis i (2..4) · n, ±1
  core::Vec3 w56_tool_;                    // W, axes 5 and 6 meeting, in the tool frame [m]
  core::Vec3 w45_zero_;                    // axes 4 and 5 meeting, at zero [m, base frame]
  core::Vec3 w56_from_w45_;                // W − that point, at zero [m, base frame]
  double h_ = 0.0;                         // W's offset along n from axis 1 [m]
  double a5_ = 0.0, b5_ = 0.0, c5_ = 0.0;  // n·R(axis 5, q5)·axis 6 = a cos + b sin + c
};

}  // namespace eugene::kinematics
