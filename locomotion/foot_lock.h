#pragma once
// Foot locking (DESIGN §4), planned over the whole motion before any leg is
// moved, as in footskate clean-up after Kovar, Schreiner & Gleicher 2002:
// the motion is offline, so each contact's pin can be chosen knowing the
// whole contact, and each correction can be eased in and out across the
// swing instead of faded after the fact.
//
// A foot's contact is a run of frames on which its heel (ankle joint) or its
// toe is planted (short gaps closed). Each contact gets one heel pin and one
// toe pin, consistent with a flat foot: the heel pin is where the blended
// ankle is on average over the contact's heel frames, and the toe pin lies a
// flat foot's length from it along the contact's mean foot direction. Pins
// are on the floor at the joints' planted heights in the sources
// (MotionLibrary::ankle_rest_height, toe_rest_height), since blended cycles
// put feet a few millimetres into or above the floor. Within a contact:
//   heel only planted   (heel strike to toe-down) the ankle is on its pin,
//                       the foot keeps its captured pitch, turned to the
//                       contact's direction; a toe below the floor is
//                       turned up onto it;
//   heel and toe        (flat foot) the ankle is on its pin and the foot lies
//                       flat, so the toe is on its pin;
//   toe only planted    (heel-off to toe-off) the toe is on its pin and the
//                       foot turns about it with the captured foot rotation
//                       (the turn of the last flat frame carried): the heel
//                       lifts as captured, and further where the leg would
//                       not reach; a toe out of reach even then leaves the
//                       floor for the rest of the contact.
// Late in a stance (heel pin behind the hip, beyond 97 % of the leg's
// length) the heel peels off and the toe carries the foot. A heel that the
// blend still has near the floor rolls up about the toe at most 0.9 × the
// DESIGN §5 contact speed on the floor, so that a heel low and slow in the
// blend stays slow; higher up it catches up with the captured roll within a
// few frames. Where legs fall short of their pins, the pelvis comes down a
// little (pelvis_lowering, at most 4 cm, smooth in time) and the plan is
// made again; it does not come down to pull an ankle lower than the blend
// has it (a heel striking toe-up, a heel starting to peel): there the IK
// takes the leg as straight as it goes toward the flat pin, and a heel
// behind the hip peels off about the toe. Between contacts the ankle's
// correction (place, height) and the foot's turn go smoothly from the value
// at the end of one contact to the value at the start of the next (a
// settling step's swing: the ankle itself, pin to pin).
// The IK pole is half a metre ahead of the unlocked knee along the pelvis's
// forward direction: the knee keeps its side, and a straight leg still has a
// bend plane. Bones are not stretched.

#include <array>
#include <vector>

#include "locomotion/motion_library.h"

namespace eugene::locomotion {

// World transforms of a pose's joints, as quaternions and positions.
struct WorldPose {
  std::vector<core::Quat> rotations;
  std::vector<core::Vec3> positions;  // [m, world]
};

// Fills `world` for `pose` (sized on first use).
void world_pose(const mocap::Skeleton& skeleton, const mocap::Pose& pose, WorldPose& world);

struct FootLockStats {
  int pinned_foot_frames = 0;   // frames × feet with a pin
  int reach_clamped = 0;        // of those, the target was out of the leg's reach
  double max_correction = 0.0;  // [m] largest horizontal move of an ankle by locking
};

// Planted flags for one frame, per foot (0 left, 1 right).
struct FootPlant {
  std::array<bool, 2> heel{false, false};
  std::array<bool, 2> toe{false, false};
  // Off the floor for a settling step (settling_step.h): the swing goes
  // from the pin before to the pin after in world space.
  std::array<bool, 2> stepping{false, false};
};

// What locking does to one foot on one frame.
struct FootTarget {
  core::Vec3 ankle = core::Vec3::Zero();     // [m, world] where the ankle goes
  core::Quat turn = core::Quat::Identity();  // [world] applied to the blended foot's world rotation
  bool heel_pinned = false, toe_pinned = false;
};

class FootLocker {
 public:
  // `fps` [frames/s] of the motion: the longest gap closed in a contact, the
  // heel's rolling speed per frame and the width of a pelvis lowering.
  FootLocker(const MotionLibrary& library, double fps);

  // Plans both feet over the motion: `blended[f]` the world pose of frame f
  // before locking, with its pelvis `lowered[f]` [m] below the blend's (see
  // pelvis_lowering), `plants[f]` its planted joints.
  void plan(const std::vector<WorldPose>& blended, const std::vector<FootPlant>& plants,
            const std::vector<double>& lowered);

  // Corrects the leg joints' local rotations of frame `frame`'s `pose`, whose
  // world transforms before locking are `world`.
  void apply(int frame, const WorldPose& world, mocap::Pose& pose, FootLockStats& stats) const;

  const FootTarget& target(int frame, int foot) const { return targets_[foot][frame]; }

  // Per frame, how far [m] below the blend's own the pelvis should be for
  // each leg to reach its pins without peeling the heel early, counting the
  // lowering the last plan() was given: smooth in time, a few centimetres at
  // most. Lower the pelvis of the blended motion to it and plan again; the
  // pins move a little with it, so repeat.
  std::vector<double> pelvis_lowering() const;

 private:
  std::vector<FootTarget> plan_foot(const mocap::LegRoles& leg, int foot,
                                    const std::vector<WorldPose>& blended,
                                    const std::vector<FootPlant>& plants, const std::vector<double>& lowered,
                                    std::vector<double>& lowering) const;
  void lock_leg(const mocap::LegRoles& leg, const FootTarget& target, const WorldPose& world,
                mocap::Pose& pose, FootLockStats& stats) const;

  const mocap::Skeleton* skeleton_;
  mocap::JointRoles roles_;
  int max_gap_frames_;                            // gaps this short inside a contact are closed
  double max_heel_step_;                          // [m/frame] on the floor
  int lowering_spread_frames_;                    // half-width of a pelvis lowering's bump
  double ankle_floor_height_, toe_floor_height_;  // [m] planted heights in the sources
  std::array<std::vector<FootTarget>, 2> targets_;
  std::vector<double> lowered_;          // [m] per frame, the last plan's pelvis lowering
  std::vector<double> needed_lowering_;  // [m] per frame, more of it, before smoothing
};

}  // namespace eugene::locomotion
