#include "robots/arm_chain.h"

#include <algorithm>

#include "robots/forward_kinematics.h"

namespace eugene::robots {

namespace {

// The joints from the base down to the tip, base first; empty when the tip is
// not below the base.
std::vector<int> joints_down(const RobotModel& model, int base, int tip) {
  std::vector<int> path;
  for (int link = tip; link != base;) {
    const int joint = model.links[static_cast<std::size_t>(link)].parent_joint;
    if (joint < 0) return {};
    path.push_back(joint);
    link = model.joints[static_cast<std::size_t>(joint)].parent_link;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

core::Result<ArmChain> arm_chain(const RobotModel& model, const std::string& base_link,
                                 const std::string& tip_link) {
  const auto refuse = [&](const std::string& reason) {
    return core::bad_input(model.file.string(), 0, "arm " + base_link + " → " + tip_link + ": " + reason);
  };
  ArmChain chain;
  chain.base_link = model.link_index(base_link);
  chain.tip_link = model.link_index(tip_link);
  if (chain.base_link < 0) return refuse("no link '" + base_link + "'");
  if (chain.tip_link < 0) return refuse("no link '" + tip_link + "'");
  const std::vector<int> path = joints_down(model, chain.base_link, chain.tip_link);
  if (path.empty() && chain.base_link != chain.tip_link) return refuse("the tip is not below the base");
  for (int j : path) {
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    if (joint.mimic) return refuse("joint '" + joint.name + "' is a mimic");
    if (joint.dof < 0) continue;
    chain.joints.push_back(j);
    chain.dofs.push_back(joint.dof);
  }
  return chain;
}

namespace {

// The chain's joints at the zero configuration in the base link's frame.
struct PlacedJoints {
  std::vector<core::Vec3> axis, point;  // [base frame], [m]
  std::vector<double> lower, upper;     // [rad]
  core::Transform tool = core::Transform::Identity();
};

core::Result<PlacedJoints> place_revolute(const RobotModel& model, const ArmChain& chain, std::size_t count,
                                          const std::string& family) {
  const auto refuse = [&](const std::string& reason) {
    return core::bad_input(model.file.string(), 0, "not a " + family + " arm: " + reason);
  };
  if (chain.joints.size() != count)
    return refuse("the chain has " + std::to_string(chain.joints.size()) + " movable joints, not " +
                  std::to_string(count));
  PlacedJoints placed;
  for (int j : joints_down(model, chain.base_link, chain.tip_link)) {
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    placed.tool = placed.tool * joint_transform(joint, 0.0);
    if (joint.dof < 0) continue;
    if (joint.type == JointType::kPrismatic) return refuse("joint '" + joint.name + "' is prismatic");
    placed.axis.push_back((placed.tool.linear() * joint.axis).normalized());
    placed.point.push_back(placed.tool.translation());
    placed.lower.push_back(joint.limits.lower);
    placed.upper.push_back(joint.limits.upper);
  }
  return placed;
}

template <class Arm>
Arm pack(const PlacedJoints& placed) {
  Arm arm;
  for (std::size_t i = 0; i < arm.axis.size(); ++i) {
    arm.axis[i] = placed.axis[i];
    arm.point[i] = placed.point[i];
    arm.lower[i] = placed.lower[i];
    arm.upper[i] = placed.upper[i];
  }
  arm.tool_at_zero = placed.tool;
  return arm;
}

}  // namespace

core::Result<kinematics::SixRArm> six_r_arm(const RobotModel& model, const ArmChain& chain) {
  auto placed = place_revolute(model, chain, 6, "6R");
  if (!placed) return std::unexpected(placed.error());
  return pack<kinematics::SixRArm>(*placed);
}

core::Result<kinematics::SevenRArm> seven_r_arm(const RobotModel& model, const ArmChain& chain) {
  auto placed = place_revolute(model, chain, 7, "7R");
  if (!placed) return std::unexpected(placed.error());
  return pack<kinematics::SevenRArm>(*placed);
}

}  // namespace eugene::robots
