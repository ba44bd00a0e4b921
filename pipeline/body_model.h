#pragma once
// The full body of an actor as capsules, one per bone, fitted to its
// skeleton, for the residual-collision check of the tuning stage (thesis
// 4.3.3.3). Each capsule belongs to the kinematic chain that tuning may move:
// spine–head (with the clavicles), the left arm, the right arm, or the legs
// (the planner's business: a leg collision goes to failure recovery).
//
// Radii are an adult's (thigh 7.5 cm, upper arm 5 cm, torso 12 cm, head
// 10 cm...) scaled by the skeleton's stature relative to 1.75 m.

#include <string>
#include <vector>

#include "core/error.h"
#include "core/geometry.h"
#include "mocap/roles.h"
#include "mocap/skeleton.h"
#include "scenes/shapes.h"

namespace eugene::pipeline {

enum class BodyChain { kSpineHead = 0, kLeftArm = 1, kRightArm = 2, kLegs = 3 };
inline constexpr int kBodyChains = 4;
const char* to_string(BodyChain chain);

struct BodyPart {
  std::string name;     // "<joint>" of the bone's upper end, e.g. "elbow_l"
  int joint = -1;       // the bone's upper end: the capsule moves with this joint's frame
  core::Vec3 from, to;  // [m, joint frame] the capsule's axis ends
  double radius = 0.0;  // [m]
  BodyChain chain = BodyChain::kSpineHead;
};

class BodyModel {
 public:
  // kBadInput when the skeleton has no usable bones (every one shorter than 1 cm).
  static core::Result<BodyModel> fit(const mocap::Skeleton& skeleton, const mocap::JointRoles& roles);

  const std::vector<BodyPart>& parts() const { return parts_; }
  // The capsule of part i (axis along its local Z, scenes::Capsule convention).
  scenes::Capsule capsule(int part) const;
  // Capsule pose [world] of part i for the joints' world transforms.
  core::Transform part_pose(int part, const std::vector<core::Transform>& joint_world) const;

 private:
  std::vector<BodyPart> parts_;
};

}  // namespace eugene::pipeline
