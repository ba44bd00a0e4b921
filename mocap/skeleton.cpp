#include "mocap/skeleton.h"

#include <cmath>
#include <set>

namespace eugene::mocap {

int Skeleton::find(std::string_view name) const {
  for (int j = 0; j < size(); ++j) {
    if (joints[j].name == name) return j;
  }
  return -1;
}

std::vector<int> Skeleton::children(int joint) const {
  std::vector<int> result;
  for (int j = joint + 1; j < size(); ++j) {
    if (joints[j].parent == joint) result.push_back(j);
  }
  return result;
}

std::string Skeleton::validate() const {
  if (joints.empty()) return "skeleton has no joints";
  std::set<std::string_view> names;
  for (int j = 0; j < size(); ++j) {
    const Joint& joint = joints[j];
    if (joint.name.empty()) return "joint " + std::to_string(j) + " has no name";
    if (!names.insert(joint.name).second) return "duplicate joint name '" + joint.name + "'";
    if (j == 0 ? joint.parent != -1 : (joint.parent < 0 || joint.parent >= j)) {
      return "joint '" + joint.name + "' is not stored after its parent";
    }
    if (!joint.offset.allFinite()) return "joint '" + joint.name + "' has a non-finite offset";
  }
  return {};
}

Pose rest_pose(const Skeleton& skeleton) {
  Pose pose;
  pose.translations.reserve(skeleton.joints.size());
  for (const Joint& joint : skeleton.joints) pose.translations.push_back(joint.offset);
  pose.rotations.assign(skeleton.joints.size(), Quat::Identity());
  return pose;
}

double Clip::duration() const { return frames.size() < 2 ? 0.0 : (frame_count() - 1) / fps; }

std::string Clip::validate() const {
  if (std::string reason = skeleton.validate(); !reason.empty()) return reason;
  if (!(fps > 0.0) || !std::isfinite(fps)) return "frame rate must be positive and finite";
  if (frames.empty()) return "clip has no frames";
  const auto joints = skeleton.joints.size();
  for (std::size_t f = 0; f < frames.size(); ++f) {
    if (frames[f].translations.size() != joints || frames[f].rotations.size() != joints) {
      return "frame " + std::to_string(f) + " does not have one value per joint";
    }
  }
  return {};
}

void forward_kinematics(const Skeleton& skeleton, const Pose& pose, std::vector<Transform>& world) {
  const int n = skeleton.size();
  world.resize(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    Transform local = Transform::Identity();
    local.translation() = pose.translations[j];
    local.linear() = pose.rotations[j].toRotationMatrix();
    const int parent = skeleton.joints[j].parent;
    world[j] = parent < 0 ? local : world[parent] * local;
  }
}

std::vector<Transform> forward_kinematics(const Skeleton& skeleton, const Pose& pose) {
  std::vector<Transform> world;
  forward_kinematics(skeleton, pose, world);
  return world;
}

void joint_positions(const Skeleton& skeleton, const Pose& pose, std::vector<Vec3>& positions) {
  const int n = skeleton.size();
  positions.resize(static_cast<std::size_t>(n));
  // World rotations accumulate as quaternions: cheaper than matrices per joint.
  thread_local std::vector<Quat> world_rotation;
  world_rotation.resize(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const int parent = skeleton.joints[j].parent;
    if (parent < 0) {
      world_rotation[j] = pose.rotations[j];
      positions[j] = pose.translations[j];
    } else {
      world_rotation[j] = world_rotation[parent] * pose.rotations[j];
      positions[j] = positions[parent] + world_rotation[parent] * pose.translations[j];
    }
  }
}

}  // namespace eugene::mocap
