#pragma once
// The full body of an actor as capsules, one per bone, fitted to its
// skeleton, for the residual-collision check of the tuning stage (thesis
// 4.3.3.3). Each capsule belongs to the kinematic chain that tuning may move:
// spine–head (with the clavicles), the left arm, the right arm, or the legs
// (the planner's business: a leg collision goes to failure recovery).
//
// Radii are an adult's (thigh 7.5 cm, upper arm 5 cm, torso 12 cm, head
// 10 cm...) scaled by the skeleton's stature relative to 1.75 m.

#include <optional>
#include <string>
#include <utility>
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

// Two parts of one body that must not overlap: an arm's part and a part of
// another chain (the torso, the head, the legs, the other arm).
struct SelfPair {
  int arm_part = -1, other_part = -1;
  // [m] how far the two capsules overlap in the standing pose: a capsule
  // model is rounder than a body (a torso capsule reaches into the armpit),
  // so only an overlap beyond what the figure standing has is a contact.
  double standing_overlap = 0.0;
};

class BodyModel {
 public:
  // `standing` is a pose of the figure standing with its arms down: the
  // self-contact pairs are measured on it. kBadInput when the skeleton has no
  // usable bones (every one shorter than 1 cm).
  static core::Result<BodyModel> fit(const mocap::Skeleton& skeleton, const mocap::JointRoles& roles,
                                     const mocap::Pose& standing);

  const std::vector<BodyPart>& parts() const { return parts_; }
  // Every arm part against every part of the other chains, but the bone the
  // arm hangs from (its clavicle: they share a joint).
  const std::vector<SelfPair>& self_pairs() const { return self_pairs_; }
  // [m] the deepest overlap beyond its standing one of the pairs whose arm
  // part belongs to `chain` (every pair when nullopt) at the joints' world
  // transforms, and that pair's index (-1 when none overlaps).
  std::pair<double, int> deepest_self_overlap(const std::vector<core::Transform>& joint_world,
                                              std::optional<BodyChain> chain = std::nullopt) const;
  // The capsule of part i (axis along its local Z, scenes::Capsule convention).
  scenes::Capsule capsule(int part) const;
  // Capsule pose [world] of part i for the joints' world transforms.
  core::Transform part_pose(int part, const std::vector<core::Transform>& joint_world) const;
  // The ends of part i's axis [m, world].
  std::pair<core::Vec3, core::Vec3> axis(int part, const std::vector<core::Transform>& joint_world) const;

 private:
  using Axis = std::pair<core::Vec3, core::Vec3>;
  std::vector<Axis> axes(const std::vector<core::Transform>& joint_world) const;  // every part's [m, world]
  double overlap(const SelfPair& pair, const std::vector<Axis>& axes) const;      // [m]

  std::vector<BodyPart> parts_;
  std::vector<SelfPair> self_pairs_;
};

// [m] self-contact deeper than this is a defect (DESIGN §5 "self-penetration"):
// skin gives a little where an arm rests on the torso.
inline constexpr double kSelfContactTolerance = 0.005;

// DESIGN §5 self-penetration of a clip: frames where an arm's capsule
// overlaps another part of the same body by more than the tolerance.
struct SelfContact {
  int frames_over = 0;
  double max_overlap_m = 0.0;
  int worst_frame = -1;
  std::string worst_pair;  // "<arm joint> in <other joint>"
};
SelfContact self_contact(const BodyModel& body, const mocap::Clip& clip);

}  // namespace eugene::pipeline
