#include "mocap/foot_lock.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "mocap/quality.h"
#include "mocap/two_bone_ik.h"

namespace eugene::mocap {
namespace {

using core::Vec2;

// Fraction of the leg's length beyond which pins are approached softly.
constexpr double kSoftReach = 0.97;

// The point at distance `radius` from `hip` and `foot_length` from `toe`
// nearest `preferred` (all [m, world]): where an ankle turned about its toe
// comes within the leg's reach. nullopt when no such point exists.
std::optional<Vec3> point_within_reach(const Vec3& hip, double radius, const Vec3& toe, double foot_length,
                                       const Vec3& preferred) {
  const Vec3 axis = hip - toe;
  const double d = axis.norm();
  if (d < 1e-9 || d > radius + foot_length || d < std::abs(radius - foot_length)) return std::nullopt;
  const Vec3 u = axis / d;
  const double a = (d * d + foot_length * foot_length - radius * radius) / (2.0 * d);
  const Vec3 centre = toe + a * u;
  const double circle = std::sqrt(std::max(0.0, foot_length * foot_length - a * a));
  Vec3 off = preferred - centre;
  off -= off.dot(u) * u;
  if (off.squaredNorm() < 1e-18) return std::nullopt;
  return centre + circle * off.normalized();
}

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

FootLocker::FootLocker(const MotionLibrary& library, int release_frames, double fps)
    : skeleton_(&library.skeleton()),
      roles_(library.roles()),
      release_frames_(std::max(0, release_frames)),
      max_contact_step_(ContactThresholds{}.speed / fps),
      ankle_floor_height_(library.ankle_rest_height()),
      toe_floor_height_(library.toe_rest_height()) {}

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
  const Vec3& hip = world.positions[leg.hip];
  const double reach = (world.positions[leg.knee] - hip).norm() + (ankle - world.positions[leg.knee]).norm();
  const double soft = kSoftReach * reach;
  const double rise = toe_floor_height_ - ankle_floor_height_;  // [m] toe above ankle on a flat foot
  const bool was_pinned = s.heel_pinned || s.toe_pinned;
  const bool was_flat = s.heel_pinned && s.toe_pinned;
  const bool was_toe = s.toe_pinned;

  // A joint of the blended motion that is low and slow is on the floor by
  // the DESIGN §5 test, whatever the contact vote says: it stays pinned.
  const auto on_floor = [&](const Vec3& now, const std::optional<Vec3>& before, double floor_height) {
    return before && now.z() - floor_height < ContactThresholds{}.height &&
           (now - *before).head<2>().norm() < max_contact_step_;
  };
  const Vec3 toe_now = ankle + foot;
  heel = heel || on_floor(ankle, s.blended_ankle, ankle_floor_height_);
  toe = toe || (has_toe && on_floor(toe_now, s.blended_toe, toe_floor_height_));
  s.blended_ankle = ankle;
  if (has_toe) s.blended_toe = toe_now;

  // Late in a stance, with the heel's pin behind the hip, the leg may no
  // longer reach it on the floor: the heel peels off (or is not put down)
  // and the toe carries the foot until it leaves the floor too. (A heel
  // strike ahead of the hip on a straight leg is not late.)
  const Vec3 across = world.positions[roles_.left_leg.hip] - world.positions[roles_.right_leg.hip];
  const Vec3 forward = across.cross(Vec3::UnitZ()).normalized();
  if (!toe) s.heel_peeled = s.toe_lifted = false;
  toe = toe && !s.toe_lifted;
  if (heel) {
    const Vec2 pin = s.heel_pinned ? s.heel_pin : Vec2(ankle_xy + s.correction);
    const Vec3 heel_on_floor(pin.x(), pin.y(), ankle_floor_height_);
    if ((heel_on_floor - hip).norm() > soft && (heel_on_floor - hip).dot(forward) < 0.0) s.heel_peeled = true;
  }
  heel = heel && !s.heel_peeled;
  // The ankle→toe vector pointing along `direction` on the floor with the toe
  // at its planted height when the ankle is at its own.
  const auto flat_foot = [&](const Vec2& direction) {
    const double along = std::sqrt(std::max(0.0, foot.squaredNorm() - rise * rise));
    return Vec3(along * direction.x(), along * direction.y(), rise);
  };

  // Pins start where the corrected foot is drawn, so locking never jumps.
  // A foot that flattens keeps whichever of its pins it already had.
  const Vec2 flat_along = flat_foot((s.turn * foot).head<2>().normalized()).head<2>();
  if (heel && !s.heel_pinned) {
    s.heel_pin = toe && s.toe_pinned ? Vec2(s.toe_pin - flat_along) : Vec2(ankle_xy + s.correction);
  }
  if (toe && heel && !s.toe_pinned) s.toe_pin = s.heel_pin + flat_along;
  if (toe && !heel && !s.toe_pinned) s.toe_pin = ankle_xy + s.correction + (s.turn * foot).head<2>();
  if (toe && !heel && was_flat) s.toe_pin = s.toe_drawn;
  // The ankle when the toe carries the foot (heel-off to toe-off): it
  // follows the captured foot rotation (with the turn of the flat foot) about
  // the toe, so the heel rises as captured; where the leg would not reach,
  // the heel rises further about the toe, and where even that is out of
  // reach the toe leaves the floor for the rest of this contact.
  std::optional<std::pair<Vec3, Quat>> carried;  // ankle [m, world], turn
  if (toe && !heel) {
    const Vec3 toe_point(s.toe_pin.x(), s.toe_pin.y(), toe_floor_height_);
    const Vec3 ankle_target = toe_point - s.turn * foot;
    if ((ankle_target - hip).norm() <= soft) {
      carried.emplace(ankle_target, s.turn);
    } else if (const auto pivoted = point_within_reach(hip, soft, toe_point, foot.norm(), ankle_target)) {
      carried.emplace(*pivoted, Quat::FromTwoVectors(s.turn * foot, toe_point - *pivoted) * s.turn);
    } else {
      s.toe_lifted = true;
      toe = false;
    }
  }
  s.heel_pinned = heel;
  s.toe_pinned = toe;

  if (heel && toe) {
    // Flat foot: the ankle stays on its pin and the foot turns about it to
    // put the toe on its pin, so neither joint drifts with the blended foot
    // (whose pitch can differ from the floor's by a few degrees).
    s.correction = s.heel_pin - ankle_xy;
    const Vec2 along = s.toe_pin - s.heel_pin;
    if (along.squaredNorm() > 1e-8 && foot.squaredNorm() > 1e-8) {
      s.turn = Quat::FromTwoVectors(foot, flat_foot(along.normalized()));
    }
    s.applied_turn = s.turn;
    s.lift = ankle_floor_height_ - ankle.z();
  } else if (toe) {
    s.applied_turn = carried->second;
    s.correction = carried->first.head<2>() - ankle_xy;
    s.lift = carried->first.z() - ankle.z();
  } else {
    // A toe leaving the floor releases the foot's turn even when the heel
    // stays down (its place and height are then the heel's pin).
    if (was_pinned && (!heel || was_toe)) {
      s.release = {s.correction, s.applied_turn, s.lift};
      s.release_left = release_frames_;
    }
    const double fade =
        s.release_left > 0 ? static_cast<double>(s.release_left) / (release_frames_ + 1) : 0.0;
    s.correction = fade * s.release.correction;
    s.turn = Quat::Identity().slerp(fade, s.release.turn);
    s.lift = fade * s.release.lift;
    if (s.release_left > 0) --s.release_left;
    s.applied_turn = s.turn;
    if (heel) {
      // Heel strike to toe-down: the ankle stays on its pin; a toe reaching
      // below the floor is turned up onto it.
      s.correction = s.heel_pin - ankle_xy;
      s.lift = ankle_floor_height_ - ankle.z();
      const Vec3 turned = s.turn * foot;
      if (has_toe && ankle_floor_height_ + turned.z() < toe_floor_height_ && turned.head<2>().norm() > 1e-4) {
        s.applied_turn = Quat::FromTwoVectors(foot, flat_foot(turned.head<2>().normalized()));
      }
    }
  }
  if (s.heel_pinned || s.toe_pinned) ++stats.pinned_foot_frames;
  if (s.correction.squaredNorm() == 0.0 && s.lift == 0.0 && s.applied_turn.vec().squaredNorm() == 0.0) {
    s.toe_drawn = ankle_xy + foot.head<2>();
    return;
  }
  stats.max_correction = std::max(stats.max_correction, s.correction.norm());

  Vec3 target(ankle.x() + s.correction.x(), ankle.y() + s.correction.y(), ankle.z() + s.lift);
  // Soft reach: near full extension a target behind the hip is drawn in
  // smoothly instead of clamped, so a pin that falls behind lets the knee
  // keep a little bend rather than the leg locking straight and snapping
  // bent when the pin is released. Ahead of the hip (a heel strike on a
  // straight leg) the hip comes toward the pin, and the leg may straighten.
  const double wanted = (target - hip).norm();
  if (wanted > soft && reach > soft && (target - hip).dot(forward) < 0.0) {
    const double eased = soft + (reach - soft) * (1.0 - std::exp(-(wanted - soft) / (reach - soft)));
    target = hip + (target - hip) * (eased / wanted);
  }
  // The pole: ahead of the knee along the pelvis's forward direction, where
  // knees bend; defined even for a straight leg.
  const Vec3 pole = world.positions[leg.knee] + 0.5 * forward;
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
  // The foot keeps its captured rotation, turned by the lock.
  const Quat foot_world = s.applied_turn * world.rotations[leg.ankle];
  pose.rotations[leg.ankle] = (ankle_parent.conjugate() * foot_world).normalized();
  s.toe_drawn = ik.end.head<2>() + (s.applied_turn * foot).head<2>();
}

}  // namespace eugene::mocap
