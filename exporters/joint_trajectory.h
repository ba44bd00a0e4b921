#pragma once
// A robot's joint trajectory as a JSON file robot users can replay (e.g. as a
// ROS trajectory_msgs/JointTrajectory): the names of its degrees of freedom,
// and per frame the time [s], positions [rad or m] and velocities [rad/s or
// m/s], with each joint's URDF velocity limit and the largest ratio of a
// velocity to its limit. Mimic and fixed joints are left out (they follow).
//
//   {"format": "eugene-joint-trajectory", "version": 1, "robot", "urdf",
//    "fps", "joints": [NAME...], "velocity_limits": [...|null],
//    "largest_velocity_ratio": {"ratio", "joint", "frame"},
//    "points": [{"time", "positions": [...], "velocities": [...]}...]}

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/error.h"
#include "robots/robot_model.h"

namespace eugene::exporters {

struct VelocityRatio {
  double ratio = 0.0;  // |velocity| / limit, 0 when no joint has a finite limit
  int dof = -1;        // RobotModel::dof_joints index, -1 when none
  int frame = -1;
};

// Per frame, central differences (one-sided at the ends) of the
// configurations [rad/s or m/s]; zeros for a single frame.
std::vector<Eigen::VectorXd> joint_velocities(const std::vector<Eigen::VectorXd>& configurations, double fps);

// The largest |velocity| / URDF limit over every frame and degree of freedom.
VelocityRatio largest_velocity_ratio(const robots::RobotModel& model,
                                     const std::vector<Eigen::VectorXd>& velocities);

// Writes the file atomically; kInternal for no configurations, ones of
// another model or a non-positive fps; kCannotWrite when it cannot be written.
core::Result<void> write_joint_trajectory(const robots::RobotModel& model,
                                          const std::vector<Eigen::VectorXd>& configurations, double fps,
                                          const std::filesystem::path& out);

}  // namespace eugene::exporters
