#include "robots/robot_model.h"

namespace eugene::robots {

namespace {

template <class Items>
int index_of(const Items& items, const std::string& name) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

int RobotModel::link_index(const std::string& link_name) const { return index_of(links, link_name); }

int RobotModel::joint_index(const std::string& joint_name) const { return index_of(joints, joint_name); }

Eigen::VectorXd RobotModel::joint_positions(const Eigen::VectorXd& configuration) const {
  Eigen::VectorXd positions = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(joints.size()));
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (joints[j].dof >= 0) positions[static_cast<Eigen::Index>(j)] = configuration[joints[j].dof];
  }
  // A mimic's leader is never a mimic itself (the loader refuses chains), so
  // one pass over the leaders' positions is enough.
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (const auto& mimic = joints[j].mimic) {
      positions[static_cast<Eigen::Index>(j)] = mimic->multiplier * positions[mimic->joint] + mimic->offset;
    }
  }
  return positions;
}

Eigen::VectorXd RobotModel::lower_limits() const {
  Eigen::VectorXd lower(dof_count());
  for (int d = 0; d < dof_count(); ++d)
    lower[d] = joints[static_cast<std::size_t>(dof_joints[d])].limits.lower;
  return lower;
}

Eigen::VectorXd RobotModel::upper_limits() const {
  Eigen::VectorXd upper(dof_count());
  for (int d = 0; d < dof_count(); ++d)
    upper[d] = joints[static_cast<std::size_t>(dof_joints[d])].limits.upper;
  return upper;
}

Eigen::VectorXd RobotModel::velocity_limits() const {
  Eigen::VectorXd velocity(dof_count());
  for (int d = 0; d < dof_count(); ++d)
    velocity[d] = joints[static_cast<std::size_t>(dof_joints[d])].limits.velocity;
  return velocity;
}

}  // namespace eugene::robots
