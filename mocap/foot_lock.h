#pragma once
// Foot locking (DESIGN §4): after blending, a planted foot is pinned where its
// contact began and the leg is re-solved with two-bone IK; when the contact
// ends the correction fades out over a few frames.
//
// Each foot has two pins, heel (ankle joint) and toe, on the floor: a pinned
// joint is held at its place and at its planted height in the sources
// (MotionLibrary::ankle_rest_height, toe_rest_height), since blended cycles
// put feet a few millimetres into or above the floor and captured toes rise
// toward toe-off. A joint is planted when the blended cycles' contact vote
// says so or the blended joint is low and slow by the DESIGN §5 test (so the
// lock and the skate figure agree on what a contact is):
//   heel only planted   (heel strike to toe-down) the ankle stays on its pin;
//                       a toe that reaches below the floor is turned up;
//   heel and toe        (flat foot) the ankle stays on its pin and the foot
//                       turns about it to put the toe on its pin; a foot
//                       that flattens keeps the pin it already had;
//   toe only planted    (heel-off to toe-off) the toe stays on its pin and
//                       the ankle follows the captured foot rotation about
//                       it: the heel lifts as captured, and further where
//                       the leg would not reach;
//   neither             the last correction (place, turn, height) fades
//                       linearly to zero.
// Late in a stance (pin behind the hip, beyond 97 % of the leg's length) the
// heel peels off and the toe carries the foot; a toe out of reach even then
// leaves the floor for the rest of the contact. The IK pole is half a metre
// ahead of the unlocked knee along the pelvis's forward direction: the knee
// keeps its side, and a straight leg still has a bend plane. A pin is placed
// where the corrected foot was drawn on the frame before, so locking never
// jumps sideways. Bones are not stretched.

#include <array>
#include <optional>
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
  // `fps` [frames/s] of the motion, for the DESIGN §5 contact speed.
  FootLocker(const MotionLibrary& library, int release_frames, double fps);

  // Corrects the leg joints' local rotations of `pose`, whose world
  // transforms are `world` (left stale for the leg joints afterwards).
  void apply(const FootPlant& plant, const WorldPose& world, Pose& pose, FootLockStats& stats);

  // Whether each foot had a pin on the last apply(), any / heel / toe.
  bool pinned(int foot) const { return feet_[foot].heel_pinned || feet_[foot].toe_pinned; }
  bool heel_pinned(int foot) const { return feet_[foot].heel_pinned; }
  bool toe_pinned(int foot) const { return feet_[foot].toe_pinned; }

 private:
  struct Correction {
    core::Vec2 correction = core::Vec2::Zero();
    Quat turn = Quat::Identity();
    double lift = 0.0;
  };
  struct FootState {
    bool heel_pinned = false, toe_pinned = false;
    bool heel_peeled = false;                  // the heel left the floor in this contact
    bool toe_lifted = false;                   // the toe left the floor, out of the leg's reach
    core::Vec2 heel_pin = core::Vec2::Zero();  // [m, world floor]
    core::Vec2 toe_pin = core::Vec2::Zero();
    core::Vec2 toe_drawn = core::Vec2::Zero();       // [m, world floor] the toe as drawn on the last frame
    core::Vec2 correction = core::Vec2::Zero();      // [m, world] added to the ankle
    Quat turn = Quat::Identity();                    // [world] foot turn about the ankle, carried
    Quat applied_turn = Quat::Identity();            // the turn drawn on this frame
    double lift = 0.0;                               // [m] added to the ankle's height
    Correction release;                              // the correction when the contact ended
    int release_left = 0;                            // frames of fade-out left
    std::optional<Vec3> blended_ankle, blended_toe;  // [m, world] on the last frame, before locking
  };

  void lock_leg(const LegRoles& leg, FootState& state, bool heel, bool toe, const WorldPose& world,
                Pose& pose, FootLockStats& stats);

  const Skeleton* skeleton_;
  JointRoles roles_;
  int release_frames_;
  double max_contact_step_;                       // [m/frame] horizontal
  double ankle_floor_height_, toe_floor_height_;  // [m] planted heights in the sources
  std::array<FootState, 2> feet_{};
};

}  // namespace eugene::mocap
