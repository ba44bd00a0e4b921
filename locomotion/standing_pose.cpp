#include "locomotion/standing_pose.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kinematics/two_bone_ik.h"

namespace eugene::locomotion {
namespace {

using core::Quat;
using core::Vec3;

struct World {
  std::vector<Vec3> positions;
  std::vector<Quat> rotations;
};

World world_of(const mocap::Skeleton& skeleton, const mocap::Pose& pose) {
  std::vector<core::Transform> transforms;
  mocap::forward_kinematics(skeleton, pose, transforms);
  World world;
  for (const core::Transform& t : transforms) {
    world.positions.push_back(t.translation());
    world.rotations.push_back(Quat(t.rotation()).normalized());
  }
  return world;
}

// Turns joint j in the world by `delta` (its children follow).
void turn_joint(const mocap::Skeleton& skeleton, mocap::Pose& pose, const World& world, int j,
                const Quat& delta) {
  const int parent = skeleton.joints[j].parent;
  const Quat parent_world = parent >= 0 ? world.rotations[parent] : Quat::Identity();
  pose.rotations[j] = (parent_world.conjugate() * delta * world.rotations[j]).normalized();
}

// The rotation taking `from` to the vector of the same length whose height is
// `rise` [m] and whose heading is from's (straight ahead when from is
// vertical).
Quat level(const Vec3& from, double rise) {
  Vec3 ahead(from.x(), from.y(), 0.0);
  if (ahead.norm() < 1e-9) ahead = Vec3::UnitX();
  const double length = from.norm();
  const double z = std::clamp(rise, -length, length);
  const Vec3 to = ahead.normalized() * std::sqrt(length * length - z * z) + Vec3(0.0, 0.0, z);
  return Quat::FromTwoVectors(from, to);
}

// The point a foot joint's segment ends at: its End Site, else its first child.
bool segment_end(const mocap::Skeleton& skeleton, const World& world, int joint, Vec3& end) {
  if (const auto& tip = skeleton.joints[joint].end_site) {
    end = world.positions[joint] + world.rotations[joint] * *tip;
    return true;
  }
  const std::vector<int> children = skeleton.children(joint);
  if (children.empty()) return false;
  end = world.positions[children.front()];
  return true;
}

}  // namespace

StandingPose make_standing_pose(const mocap::Skeleton& skeleton, const mocap::JointRoles& roles,
                                const StandingPoseInput& input) {
  const int joints = skeleton.size();
  const int pelvis = roles.pelvis;
  mocap::Pose pose = mocap::rest_pose(skeleton);
  for (int j = 0; j < joints; ++j) {
    pose.rotations[j] = input.rotations[j];
    pose.translations[j] = input.translations[j];
  }
  const PelvisAncestry& ancestry = input.ancestry;
  const auto place_pelvis = [&](double height) {
    ancestry.place(pose, pelvis, input.rotations[pelvis], Vec3(0.0, 0.0, height));
  };
  place_pelvis(input.pelvis_height);

  // The pelvis at the height where the shorter reach of the two legs puts
  // its ankle in its place at kStandingReach of its length.
  World world = world_of(skeleton, pose);
  const mocap::LegRoles* legs[] = {&roles.left_leg, &roles.right_leg};
  double pelvis_height = std::numeric_limits<double>::infinity();
  for (const mocap::LegRoles* leg : legs) {
    const Vec3& hip = world.positions[leg->hip];
    const double length = (world.positions[leg->knee] - hip).norm() +
                          (world.positions[leg->ankle] - world.positions[leg->knee]).norm();
    const double side = leg == &roles.left_leg ? 1.0 : -1.0;
    const double lateral = std::max(side * hip.y(), 0.5 * kStandingWidth) - side * hip.y();
    const double reach = kStandingReach * length;
    const double drop = std::sqrt(std::max(0.0, reach * reach - lateral * lateral));
    pelvis_height =
        std::min(pelvis_height, world.positions[pelvis].z() - hip.z() + input.ankle_height + drop);
  }
  place_pelvis(pelvis_height);
  world = world_of(skeleton, pose);

  for (const mocap::LegRoles* leg : legs) {
    // Each ankle under its hip, the knee bending forward.
    const Vec3& hip = world.positions[leg->hip];
    const Vec3& knee = world.positions[leg->knee];
    const double side = leg == &roles.left_leg ? 1.0 : -1.0;
    const double lateral = side * std::max(side * hip.y(), 0.5 * kStandingWidth);
    const Vec3 target(hip.x(), lateral, input.ankle_height);
    const kinematics::TwoBoneIkSolution ik = kinematics::solve_two_bone_ik(
        hip, knee, world.positions[leg->ankle], target, knee + 0.5 * Vec3::UnitX());
    turn_joint(skeleton, pose, world, leg->hip, ik.upper);
    world = world_of(skeleton, pose);
    turn_joint(skeleton, pose, world, leg->knee, ik.lower * ik.upper.conjugate());
    world = world_of(skeleton, pose);
    // The foot flat: the toe at its planted height, its heading kept; then
    // the toes level with it.
    if (leg->toe < 0) continue;
    const Vec3 foot = world.positions[leg->toe] - world.positions[leg->ankle];
    turn_joint(skeleton, pose, world, leg->ankle, level(foot, input.toe_height - input.ankle_height));
    world = world_of(skeleton, pose);
    Vec3 tip;
    if (segment_end(skeleton, world, leg->toe, tip)) {
      turn_joint(skeleton, pose, world, leg->toe, level(tip - world.positions[leg->toe], 0.0));
      world = world_of(skeleton, pose);
    }
  }

  StandingPose standing;
  standing.rotations.assign(pose.rotations.begin(), pose.rotations.end());
  standing.rotations[pelvis] = (ancestry.above_rotation * pose.rotations[pelvis]).normalized();
  standing.pelvis_height = pelvis_height;
  return standing;
}

}  // namespace eugene::locomotion
