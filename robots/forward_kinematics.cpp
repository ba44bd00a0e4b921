#include "robots/forward_kinematics.h"

#include <Eigen/Geometry>

namespace eugene::robots {

core::Transform joint_transform(const Joint& joint, double position) {
  switch (joint.type) {
    case JointType::kRevolute:
    case JointType::kContinuous:
      return joint.origin * Eigen::AngleAxisd(position, joint.axis);
    case JointType::kPrismatic:
      return joint.origin * Eigen::Translation3d(position * joint.axis);
    case JointType::kFixed:
      break;
  }
  return joint.origin;
}

std::vector<core::Transform> link_poses(const RobotModel& model, const Eigen::VectorXd& configuration,
                                        const core::Transform& root) {
  const Eigen::VectorXd positions = model.joint_positions(configuration);
  std::vector<core::Transform> poses(model.links.size(), core::Transform::Identity());
  poses[static_cast<std::size_t>(model.root_link)] = root;
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const Joint& joint = model.joints[j];
    poses[static_cast<std::size_t>(joint.child_link)] =
        poses[static_cast<std::size_t>(joint.parent_link)] *
        joint_transform(joint, positions[static_cast<Eigen::Index>(j)]);
  }
  return poses;
}

}  // namespace eugene::robots
