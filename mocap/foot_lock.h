#pragma once
// Foot locking (DESIGN §4): after blending, a planted foot is pinned where its
// contact began and the leg is re-solved with two-bone IK; when the contact
// ends the correction fades out over a few frames.
//
// Pins are horizontal. Heights stay as blended from the sources, which put
// planted feet on their floor (within the sources' own noise), so a heel can
// still rise at heel-off; the skate the pins remove is horizontal, the DESIGN
// §5 measure. Each foot has two pins, heel (ankle joint) and toe:
//   toe planted         (toe-down to toe-off) the toe stays on its pin and
//                       the ankle follows the captured foot rotation about
//                       it: the foot flattens, rolls and lifts its heel as
//                       captured, at the captured heights;
//   heel only planted   (heel strike to toe-down) the ankle stays on its pin;
//   neither             the last correction fades linearly to zero.
// The IK pole is half a metre ahead of the unlocked knee along the pelvis's
// forward direction: the knee keeps its side, and a straight leg still has a
// bend plane. A pin is placed where the corrected foot was drawn on the frame before, so
// locking never jumps. Bones are not stretched: a pin out of the leg's reach
// leaves the ankle at full extension toward it (counted in the stats).

#include <array>
#include <vector>

#include "mocap/motion_library.h"

namespace eugene::mocap {

// World transforms of a pose's joints, as quaternions and positions.
struct WorldPose {
  std::vector<Quat> rotations;
  std::vector<Vec3> positions;  // [m, world]
};

// Fills `world` for `pose` (sized on first use).
void world_pose(const Skeleton& skeleton, const Pose& pose, WorldPose& world);

struct FootLockStats {
  int pinned_foot_frames = 0;   // frames × feet with a pin
  int reach_clamped = 0;        // of those, the target was out of the leg's reach
  double max_correction = 0.0;  // [m] largest horizontal move of an ankle by locking
};

// Planted flags for one frame, per foot (0 left, 1 right).
struct FootPlant {
  std::array<bool, 2> heel{false, false};
  std::array<bool, 2> toe{false, false};
};

class FootLocker {
 public:
  FootLocker(const MotionLibrary& library, int release_frames);

  // Corrects the leg joints' local rotations of `pose`, whose world
  // transforms are `world` (left stale for the leg joints afterwards).
  void apply(const FootPlant& plant, const WorldPose& world, Pose& pose, FootLockStats& stats);

  // Whether each foot had a pin on the last apply(), any / heel / toe.
  bool pinned(int foot) const { return feet_[foot].heel_pinned || feet_[foot].toe_pinned; }
  bool heel_pinned(int foot) const { return feet_[foot].heel_pinned; }
  bool toe_pinned(int foot) const { return feet_[foot].toe_pinned; }

 private:
  struct FootState {
    bool heel_pinned = false, toe_pinned = false;
    core::Vec2 heel_pin = core::Vec2::Zero();  // [m, world floor]
    core::Vec2 toe_pin = core::Vec2::Zero();
    core::Vec2 correction = core::Vec2::Zero();  // [m, world] added to the ankle
    core::Vec2 release_correction = core::Vec2::Zero();
    int release_left = 0;  // frames of fade-out left
  };

  void lock_leg(const LegRoles& leg, FootState& state, bool heel, bool toe, const WorldPose& world,
                Pose& pose, FootLockStats& stats);

  const Skeleton* skeleton_;
  JointRoles roles_;
  int release_frames_;
  std::array<FootState, 2> feet_{};
};

}  // namespace eugene::mocap
