#pragma once
// Where each link of a robot is for a configuration.

#include <vector>

#include <Eigen/Core>

#include "core/geometry.h"
#include "robots/robot_model.h"

namespace eugene::robots {

// Every link's frame [m, world], indexed as RobotModel::links, for a
// configuration (RobotModel::dof_joints order, [rad or m], size dof_count())
// with the root link at `root` [m, world]. Positions beyond the limits are
// placed as given: limits are the caller's to keep.
std::vector<core::Transform> link_poses(const RobotModel& model, const Eigen::VectorXd& configuration,
                                        const core::Transform& root = core::Transform::Identity());

// The child link's frame relative to its parent link's frame for the joint at
// `position` [rad or m].
core::Transform joint_transform(const Joint& joint, double position);

}  // namespace eugene::robots
