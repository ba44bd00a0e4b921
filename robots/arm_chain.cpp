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

core::Result<kinematics::SixRArm> six_r_arm(const RobotModel& model, const ArmChain& chain) {
  const auto refuse = [&](const std::string& reason) {
    return core::bad_input(model.file.string(), 0, "not a 6R arm: " + reason);
  };
  if (chain.joints.size() != 6)
    return refuse("the chain has " + std::to_string(chain.joints.size()) + " movable joints, not 6");
  kinematics::SixRArm arm;
  core::Transform frame = core::Transform::Identity();
  std::size_t next = 0;
  for (int j : joints_down(model, chain.base_link, chain.tip_link)) {
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    frame = frame * joint_transform(joint, 0.0);
    if (joint.dof < 0) continue;
    if (joint.type == JointType::kPrismatic) return refuse("joint '" + joint.name + "' is prismatic");
    arm.axis[next] = (frame.linear() * joint.axis).normalized();
    arm.point[next] = frame.translation();
    arm.lower[next] = joint.limits.lower;
    arm.upper[next] = joint.limits.upper;
    ++next;
  }
  arm.tool_at_zero = frame;
  return arm;
}

}  // namespace eugene::robots
