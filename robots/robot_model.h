#pragma once
// A robot as its URDF describes it (urdf_loader.h builds it): a tree of links
// joined by fixed, revolute, continuous and prismatic joints, with limits,
// inertials and geometry. Constant once loaded, like the planner's reduced
// model; forward_kinematics.h places it.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/geometry.h"

namespace eugene::robots {

enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic };

// URDF's <limit>. A continuous joint has no position limits (±infinity); a
// velocity or effort of 0 in the file means "not given" and reads as infinity.
struct JointLimits {
  double lower = 0.0;     // [rad, or m for a prismatic joint]
  double upper = 0.0;     // [rad, or m]
  double velocity = 0.0;  // [rad/s, or m/s], > 0
  double effort = 0.0;    // [N·m, or N], > 0
};

// The joint moves as multiplier · (position of `joint`) + offset.
struct Mimic {
  int joint = -1;  // index in RobotModel::joints, never itself a mimic
  double multiplier = 1.0;
  double offset = 0.0;  // [rad, or m]
};

struct Joint {
  std::string name;
  JointType type = JointType::kFixed;
  int parent_link = -1;
  int child_link = -1;
  // The child link's frame in the parent link's frame at position 0 [m].
  core::Transform origin = core::Transform::Identity();
  core::Vec3 axis =
      core::Vec3::UnitX();  // unit, in the child link's frame (= the joint frame); unused when fixed
  JointLimits limits;
  std::optional<Mimic> mimic;
  int dof = -1;  // index in a configuration vector; -1 for fixed and mimic joints
  int line = 0;  // of its <joint> element in the URDF file
};

struct Inertial {
  double mass = 0.0;                                    // [kg]
  core::Transform frame = core::Transform::Identity();  // centre of mass and inertia axes, link frame [m]
  core::Mat3 inertia = core::Mat3::Zero();              // about the centre of mass, in `frame` [kg·m²]
};

struct Geometry {
  enum class Kind { kBox, kCylinder, kSphere, kMesh };
  Kind kind = Kind::kBox;
  core::Transform origin = core::Transform::Identity();  // in the link frame [m]
  core::Vec3 size = core::Vec3::Zero();                  // box edge lengths [m]
  double radius = 0.0;                                   // cylinder and sphere [m]
  double length = 0.0;                                   // cylinder, along its local Z [m]
  std::filesystem::path mesh;                            // resolved file (mesh_import.h reads it)
  core::Vec3 scale = core::Vec3::Ones();                 // mesh only, per axis
  std::optional<std::array<double, 4>> rgba;  // visual colour, linear 0..1, when the URDF gives one
  int line = 0;                               // of its <visual> or <collision> element
};

struct Link {
  std::string name;
  int parent_joint = -1;  // -1 for the root
  std::vector<int> child_joints;
  std::optional<Inertial> inertial;
  std::vector<Geometry> visuals;
  std::vector<Geometry> collisions;
  int line = 0;
};

struct RobotModel {
  std::string name;
  std::filesystem::path file;  // the URDF it was read from
  std::vector<Link> links;
  std::vector<Joint> joints;  // parents before children: FK walks them in order
  int root_link = 0;
  std::vector<int> dof_joints;  // RobotModel::joints index of each configuration entry

  int dof_count() const { return static_cast<int>(dof_joints.size()); }
  // -1 when absent.
  int link_index(const std::string& link_name) const;
  int joint_index(const std::string& joint_name) const;
  // Every joint's position from a configuration [rad or m], mimics applied;
  // fixed joints get 0.
  Eigen::VectorXd joint_positions(const Eigen::VectorXd& configuration) const;
  // Lower and upper position limit of each configuration entry (±infinity
  // for continuous joints).
  Eigen::VectorXd lower_limits() const;
  Eigen::VectorXd upper_limits() const;
  Eigen::VectorXd velocity_limits() const;  // [rad/s or m/s]
};

}  // namespace eugene::robots
