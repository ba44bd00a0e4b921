#include "planning/reach.h"

#include <algorithm>
#include <cmath>

namespace eugene::planning {
namespace {

// Proportions of the arm's reach R (shoulder to palm) that the default human
// has with R = 0.60 m: a fully flexed arm still holds the palm 0.42 R away,
// the palm rises at most 0.3 R above the shoulder and drops 0.9 R below it,
// and stays 0.17 R in front of the body axis.
constexpr double kFlexedRatio = 0.42;
constexpr double kBelowShoulderRatio = 0.9;
constexpr double kAboveShoulderRatio = 0.3;
constexpr double kForwardRatio = 0.17;
constexpr double kPalmRatio = 1.1;  // palm centre beyond the wrist, relative to upper arm + forearm

ReachModel proportional(double shoulder_height, double half_span, double reach) {
  ReachModel model;
  for (auto [shell, side] : {std::pair{&model.left, 1.0}, std::pair{&model.right, -1.0}}) {
    shell->shoulder = core::Vec3(0.0, side * half_span, shoulder_height);
    shell->r_max = reach;
    shell->r_min = kFlexedRatio * reach;
    shell->z_min = shoulder_height - kBelowShoulderRatio * reach;
    shell->z_max = shoulder_height + kAboveShoulderRatio * reach;
    shell->min_forward = kForwardRatio * reach;
  }
  return model;
}

std::string validate_shell(const HandShell& shell, const char* side) {
  const bool finite = shell.shoulder.allFinite() && std::isfinite(shell.r_min) &&
                      std::isfinite(shell.r_max) && std::isfinite(shell.z_min) &&
                      std::isfinite(shell.z_max) && std::isfinite(shell.min_forward);
  if (!finite) return std::string(side) + " hand: values must be finite";
  if (!(shell.r_min >= 0 && shell.r_min < shell.r_max))
    return std::string(side) + " hand: need 0 <= r_min < r_max";
  if (!(shell.z_min < shell.z_max)) return std::string(side) + " hand: need z_min < z_max";
  return {};
}

}  // namespace

double HandShell::margin(const core::Vec3& palm) const {
  const double r = (palm - shoulder).norm();
  return std::min({r - r_min, r_max - r, palm.z() - z_min, z_max - palm.z(), palm.x() - min_forward});
}

std::string ReachModel::validate() const {
  if (auto reason = validate_shell(left, "left"); !reason.empty()) return reason;
  return validate_shell(right, "right");
}

ReachModel ReachModel::human_default() { return proportional(1.42, 0.19, 0.60); }

core::Result<ReachModel> ReachModel::from_skeleton(const mocap::Skeleton& skeleton,
                                                   const mocap::JointRoles& roles,
                                                   const mocap::Pose* standing) {
  const auto valid = [&](int joint) { return joint >= 0 && joint < skeleton.size(); };
  for (const mocap::ArmRoles* arm : {&roles.left_arm, &roles.right_arm}) {
    if (!valid(arm->shoulder) || !valid(arm->elbow) || !valid(arm->wrist)) {
      return core::fail(core::ErrorCode::kBadInput, "reach model: the skeleton's arm roles are incomplete");
    }
  }
  const std::vector<int> feet = {roles.left_leg.ankle, roles.right_leg.ankle, roles.left_leg.toe,
                                 roles.right_leg.toe};
  std::vector<core::Vec3> position;
  mocap::joint_positions(skeleton, standing ? *standing : mocap::rest_pose(skeleton), position);
  double floor = std::numeric_limits<double>::infinity();
  for (int foot : feet) {
    if (valid(foot)) floor = std::min(floor, position[foot].z());
  }
  if (!std::isfinite(floor)) {
    return core::fail(core::ErrorCode::kBadInput, "reach model: the skeleton has no ankle joints");
  }
  const auto& left = roles.left_arm;
  const auto& right = roles.right_arm;
  // Bone lengths are the children's rest offsets, so the rest pose's own
  // arm posture (T, A or arms down) does not matter.
  const double arm_left =
      skeleton.joints[left.elbow].offset.norm() + skeleton.joints[left.wrist].offset.norm();
  const double arm_right =
      skeleton.joints[right.elbow].offset.norm() + skeleton.joints[right.wrist].offset.norm();
  const double reach = kPalmRatio * 0.5 * (arm_left + arm_right);
  const double shoulder_height = 0.5 * (position[left.shoulder].z() + position[right.shoulder].z()) - floor;
  const double half_span = 0.5 * (position[left.shoulder] - position[right.shoulder]).head<2>().norm();
  if (!(reach > 0.05) || !(shoulder_height > reach)) {
    return core::fail(
        core::ErrorCode::kBadInput,
        "reach model: implausible arm length or shoulder height (is the skeleton Z up, in metres?)");
  }
  ReachModel model = proportional(shoulder_height, half_span, reach);
  if (auto reason = model.validate(); !reason.empty()) {
    return core::fail(core::ErrorCode::kBadInput, "reach model: " + reason);
  }
  return model;
}

}  // namespace eugene::planning
