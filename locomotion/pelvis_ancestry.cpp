#include "locomotion/pelvis_ancestry.h"

namespace eugene::locomotion {

PelvisAncestry PelvisAncestry::of(const mocap::Skeleton& skeleton, int pelvis, const mocap::Pose& reference) {
  PelvisAncestry ancestry;
  for (int j = skeleton.joints[pelvis].parent; j >= 0; j = skeleton.joints[j].parent)
    ancestry.joints.insert(ancestry.joints.begin(), j);
  for (int j : ancestry.joints) {
    ancestry.translations.push_back(reference.translations[j]);
    ancestry.rotations.push_back(reference.rotations[j]);
    core::Transform local = core::Transform::Identity();
    local.translation() = reference.translations[j];
    local.linear() = reference.rotations[j].toRotationMatrix();
    ancestry.above = ancestry.above * local;
  }
  ancestry.above_rotation = core::Quat(ancestry.above.rotation());
  return ancestry;
}

void PelvisAncestry::place(mocap::Pose& pose, int pelvis, const core::Quat& world_rotation,
                           const core::Vec3& world_position) const {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    pose.rotations[joints[i]] = rotations[i];
    pose.translations[joints[i]] = translations[i];
  }
  pose.rotations[pelvis] = (above_rotation.conjugate() * world_rotation).normalized();
  pose.translations[pelvis] = above.inverse() * world_position;
}

}  // namespace eugene::locomotion
