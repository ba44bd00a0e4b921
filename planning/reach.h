#pragma once
// The non-rigid link between an actor and the object it carries (thesis 3.3,
// after Cortés & Siméon 2005): each hand's reachable workspace is a spherical
// shell around its shoulder, cut by a height band and kept in front of the
// body. A configuration satisfies the link when every grasp frame lies inside
// its hand's shell; with several carriers the object is thereby confined to
// their cooperative reachable workspace (the intersection of the shells).
//
// Base frame of an actor: origin on the floor at the cylinder's axis, +X the
// heading, +Y to the actor's left, +Z up.

#include "core/error.h"
#include "core/geometry.h"
#include "mocap/roles.h"
#include "mocap/skeleton.h"
#include "scenes/scene.h"

namespace eugene::planning {

struct HandShell {
  core::Vec3 shoulder = core::Vec3::Zero();  // [m, actor base frame] centre of the shell
  double r_min = 0.25;                       // [m] closest the palm comes to the shoulder (arm flexed)
  double r_max = 0.60;                       // [m] farthest (arm extended, short of locking)
  double z_min = 0.88;                       // [m, above the floor] lowest palm height
  double z_max = 1.60;                       // [m, above the floor] highest palm height
  double min_forward = 0.10;                 // [m, base frame x] hands stay in front of the body

  // Signed distance-like margin [m] of a palm position [m, base frame] to the
  // shell's boundary: >= 0 inside, negative by how far it is outside.
  double margin(const core::Vec3& palm) const;
  bool contains(const core::Vec3& palm) const { return margin(palm) >= 0.0; }
};

struct ReachModel {
  HandShell left, right;

  const HandShell& hand(scenes::Hand hand) const { return hand == scenes::Hand::kLeft ? left : right; }
  std::string validate() const;  // empty when usable

  // A 1.75 m adult: shoulders 1.42 m high and ±0.19 m to the sides, palms
  // 0.25–0.60 m from the shoulder, 0.88–1.60 m above the floor, ≥ 0.10 m in front.
  static ReachModel human_default();

  // Measured from a skeleton's rest pose (Z up, metres, as mocap loads it):
  // shoulder height above the lowest foot joint, half the shoulder span, and
  // the arm's length (upper arm + forearm, plus a palm of 10 % of that). The
  // ratios of human_default() are kept, so a taller skeleton reaches further.
  // `standing`, when given, is measured instead of the rest pose: some
  // captures' rest poses are not a standing figure (the Bandai Namco one has
  // every bone along one axis).
  static core::Result<ReachModel> from_skeleton(const mocap::Skeleton& skeleton,
                                                const mocap::JointRoles& roles,
                                                const mocap::Pose* standing = nullptr);
};

}  // namespace eugene::planning
