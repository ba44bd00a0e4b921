#include "mocap/foot_lock.h"

#include <algorithm>
#include <cmath>

#include "mocap/two_bone_ik.h"

namespace eugene::mocap {
namespace {

using core::Vec2;

// Fraction of the leg's length beyond which pins are approached softly.
constexpr double kSoftReach = 0.97;

}  // namespace

void world_pose(const Skeleton& skeleton, const Pose& pose, WorldPose& world) {
  const int n = skeleton.size();
  world.rotations.resize(static_cast<std::size_t>(n));
  world.positions.resize(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const int parent = skeleton.joints[j].parent;
    if (parent < 0) {
      world.rotations[j] = pose.rotations[j];
      world.positions[j] = pose.translations[j];
    } else {
      world.rotations[j] = world.rotations[parent] * pose.rotations[j];
      world.positions[j] = world.positions[parent] + world.rotations[parent] * pose.translations[j];
    }
  }
}

FootLocker::FootLocker(const MotionLibrary& library, int release_frames)
    : skeleton_(&library.skeleton()), roles_(library.roles()), release_frames_(std::max(0, release_frames)) {}

void FootLocker::apply(const FootPlant& plant, const WorldPose& world, Pose& pose, FootLockStats& stats) {
  lock_leg(roles_.left_leg, feet_[0], plant.heel[0], plant.toe[0], world, pose, stats);
  lock_leg(roles_.right_leg, feet_[1], plant.heel[1], plant.toe[1], world, pose, stats);
}

void FootLocker::lock_leg(const LegRoles& leg, FootState& s, bool heel, bool toe, const WorldPose& world,
                          Pose& pose, FootLockStats& stats) {
  const bool has_toe = leg.toe >= 0;
  toe = toe && has_toe;
  const Vec3& ankle = world.positions[leg.ankle];
  const Vec2 ankle_xy = ankle.head<2>();
  const Vec3 foot = has_toe ? Vec3(world.positions[leg.toe] - ankle) : Vec3::Zero();
  const bool was_pinned = s.heel_pinned || s.toe_pinned;

  // Pins start where the corrected foot is drawn, so locking never jumps.
  if (heel && !s.heel_pinned) s.heel_pin = ankle_xy + s.correction;
  if (toe && !s.toe_pinned) s.toe_pin = ankle_xy + s.correction + foot.head<2>();
  s.heel_pinned = heel;
  s.toe_pinned = toe;

  if (s.toe_pinned) {
    // From toe-down to toe-off the toe carries the foot: the ankle follows
    // the captured foot rotation about it, so the foot flattens, rolls and
    // its heel rises as captured, and both joints keep their captured heights.
    s.correction = s.toe_pin - (ankle_xy + foot.head<2>());
  } else if (s.heel_pinned) {
    // Heel strike to toe-down.
    s.correction = s.heel_pin - ankle_xy;
  } else {
    if (was_pinned) {
      s.release_correction = s.correction;
      s.release_left = release_frames_;
    }
    const double fade =
        s.release_left > 0 ? static_cast<double>(s.release_left) / (release_frames_ + 1) : 0.0;
    s.correction = fade * s.release_correction;
    if (s.release_left > 0) --s.release_left;
  }
  if (s.heel_pinned || s.toe_pinned) ++stats.pinned_foot_frames;
  if (s.correction.squaredNorm() == 0.0) return;
  stats.max_correction = std::max(stats.max_correction, s.correction.norm());

  Vec3 target(ankle.x() + s.correction.x(), ankle.y() + s.correction.y(), ankle.z());
  // Soft reach: near full extension the target is drawn in smoothly instead
  // of clamped, so a pin that falls behind (late stance) lets the knee keep
  // a little bend and the foot slides a few millimetres, rather than the leg
  // locking straight and snapping bent when the pin is released.
  const Vec3& hip = world.positions[leg.hip];
  const double reach = (world.positions[leg.knee] - hip).norm() + (ankle - world.positions[leg.knee]).norm();
  const double soft = kSoftReach * reach, wanted = (target - hip).norm();
  if (wanted > soft && reach > soft) {
    const double eased = soft + (reach - soft) * (1.0 - std::exp(-(wanted - soft) / (reach - soft)));
    target = hip + (target - hip) * (eased / wanted);
  }
  // The pole: ahead of the knee along the pelvis's forward direction, where
  // knees bend; defined even for a straight leg.
  const Vec3 across = world.positions[roles_.left_leg.hip] - world.positions[roles_.right_leg.hip];
  const Vec3 pole = world.positions[leg.knee] + 0.5 * across.cross(Vec3::UnitZ()).normalized();
  const TwoBoneIkSolution ik =
      solve_two_bone_ik(world.positions[leg.hip], world.positions[leg.knee], ankle, target, pole);
  if (ik.clamped && (s.heel_pinned || s.toe_pinned)) ++stats.reach_clamped;

  // New local rotations from world-frame deltas. Joints between hip and knee
  // or knee and ankle keep their locals and so follow their parents.
  const auto& joints = skeleton_->joints;
  const auto parent_world = [&](int j) { return world.rotations[joints[j].parent]; };
  pose.rotations[leg.hip] =
      (parent_world(leg.hip).conjugate() * ik.upper * world.rotations[leg.hip]).normalized();
  const Quat knee_parent = ik.upper * parent_world(leg.knee);
  pose.rotations[leg.knee] = (knee_parent.conjugate() * ik.lower * world.rotations[leg.knee]).normalized();
  const Quat ankle_parent = ik.lower * parent_world(leg.ankle);
  const Quat& foot_world = world.rotations[leg.ankle];  // the foot keeps its captured rotation
  pose.rotations[leg.ankle] = (ankle_parent.conjugate() * foot_world).normalized();
}

}  // namespace eugene::mocap
