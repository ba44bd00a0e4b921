#pragma once
// Closed-form inverse kinematics of the PR2 family of 7R arms with the
// upper-arm roll (joint 3) as the free joint, as the Tolani arm has its
// swivel (DESIGN §4 "Manipulation"). The family, at the zero configuration:
// joint 2 perpendicular to joint 1; joints 2 and 3 meeting at the shoulder
// point S, joint 3 perpendicular to both and along the common normal from
// joint 1 to S (the shoulder offset, 0.1 m on the PR2; 0 makes a spherical
// shoulder); joint 4 parallel to joint 2 and meeting joint 3 at the elbow E;
// the wrist centre W, where joints 5, 6 and 7 meet, on joint 3's line beyond E.
//
// For a fixed joint 3 the wrist centre alone fixes joints 1, 2 and 4: in the
// frame of joint 1, W's height and its distance from S give a quadratic in
// cos q4, then q2 and q1 follow in closed form (up to 4 solutions); the wrist
// is two Paden–Kahan subproblems (2 solutions). Joint 3 is searched from the
// reference value outward on a 0.25° grid within its limits (then a 0.01°
// one, for poses whose feasible rolls are a sliver); the first value with a
// solution within every limit wins.

#include <array>
#include <optional>
#include <vector>

#include "core/error.h"
#include "core/geometry.h"

namespace eugene::kinematics {

using SevenJoints = std::array<double, 7>;  // [rad], joint 1 (shoulder pan) first

struct SevenRArm {
  std::array<core::Vec3, 7> axis;   // unit direction of each joint axis at zero [base frame]
  std::array<core::Vec3, 7> point;  // a point of each joint axis at zero [m, base frame]
  core::Transform tool_at_zero = core::Transform::Identity();  // [m, base frame]
  SevenJoints lower{}, upper{};                                // [rad]; ±infinity for continuous joints
};

class SevenRIk {
 public:
  // kBadInput naming the first property of the family the arm lacks.
  static core::Result<SevenRIk> make(const SevenRArm& arm);

  // Every solution with joint 3 at `roll` [rad], within the limits, each angle
  // the value nearest `reference`.
  std::vector<SevenJoints> solve_at_roll(const core::Transform& target, double roll,
                                         const SevenJoints& reference) const;

  // The solution nearest `previous` at the joint-3 value nearest previous[2]
  // that has one; nullopt when the pose is out of reach within the limits.
  std::optional<SevenJoints> solve_nearest(const core::Transform& target, const SevenJoints& previous) const;

  core::Transform forward(const SevenJoints& q) const;  // tool frame [m, base frame]
  const SevenRArm& arm() const { return arm_; }

 private:
  SevenRArm arm_;
  core::Vec3 x_, y_, z_;              // frame of joint 1: z along joint 1, y along joint 2, x = y × z
  core::Vec3 foot_;                   // S's foot on joint 1's axis [m, base frame]
  double offset_ = 0.0;               // |S − foot| along x [m]
  double upper_arm_ = 0.0;            // S to E along x [m]
  double forearm_ = 0.0;              // E to W along x [m]
  double sign3_ = 1.0, sign4_ = 1.0;  // joint 3 · x, joint 4 · y
  core::Vec3 wrist_tool_;             // W in the tool frame [m]
};

}  // namespace eugene::kinematics
