#include "locomotion/foot_lock.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <utility>

#include "kinematics/two_bone_ik.h"
#include "locomotion/foot_geometry.h"
#include "locomotion/quality.h"

namespace eugene::locomotion {
namespace {

using core::Vec2;
using foot_geometry::close_gaps;
using foot_geometry::lowering_to_reach;
using foot_geometry::pelvis_forward;
using foot_geometry::point_within_reach;
using foot_geometry::rolled_toward;

// Fraction of the leg's length beyond which pins are approached softly,
// unless the captured leg itself is straighter there: a walk's stance knee
// bends by 5° or less, which a fixed 0.97 (28° of knee bend) turned into a
// crouch, the pelvis lowered to match.
constexpr double kSoftReach = 0.97;
// The straightest a leg is taken to by locking, as a fraction of its length.
constexpr double kFullReach = 0.9995;

// The soft reach [m] of a leg of length `reach` whose captured ankle is
// `captured` [m] from the hip.
double soft_reach(double reach, double captured) {
  return std::clamp(captured, kSoftReach * reach, kFullReach * reach);
}
// [s] the longest time a foot may leave the floor inside one contact.
constexpr double kMaxGap = 0.1;
// Of the DESIGN §5 contact speed: the fastest a heel still within the
// contact height moves on the floor as it peels off about the toe.
constexpr double kHeelPeelSpeed = 0.9;
// Of max_heel_step_: how fast a heel above the contact height catches up
// with the captured roll.
constexpr double kCatchUp = 3.0;
// Of the span between the soft and the full reach: how far beyond the soft
// reach a gradually rolling heel may go, where the soft reach draws it in
// by a millimetre at most.
constexpr double kRollingSlack = 0.3;
// [m] the least a swinging foot clears the floor by at mid-swing, and of the
// swing's travel, the least for short steps.
constexpr double kSwingClearance = 0.03;
constexpr double kSwingClearanceShare = 0.25;
// [m] the most the pelvis comes down for the legs to reach their pins.
constexpr double kMaxLowering = 0.04;
// [m] a lowering aims this much within the soft reach: the second plan's
// pins can differ a little from the first's.
constexpr double kLoweringMargin = 0.005;
// [s] half-width of the smooth bump a pelvis lowering is spread over.
constexpr double kLoweringSpread = 0.15;

// Plans one foot over the whole motion (see foot_lock.h).
struct FootPlanner {
  const mocap::LegRoles& leg;
  const mocap::JointRoles& roles;
  const std::vector<WorldPose>& blended;  // before locking, pelvis lowered by `lowered`
  const std::vector<double>& lowered;     // [m] per frame
  double ankle_floor, toe_floor;          // [m] planted heights in the sources
  double design_floor;                    // [m] the blend's planted ankle height by DESIGN §5
  double max_heel_step;                   // [m/frame] of a rolling heel near the floor
  double foot_length;                     // [m] ankle to toe, 0 without a toe joint

  // One contact's pins [m, world] and its foot direction on the floor.
  struct Pins {
    core::Vec2 direction = core::Vec2::UnitX();
    core::Vec3 heel = core::Vec3::Zero(), toe = core::Vec3::Zero();
  };

  // Per frame, where the foot goes; raises `lowering` [m] per frame to
  // what the pins ask of the pelvis. `stepping` marks settling-step frames.
  std::vector<FootTarget> plan(const std::vector<unsigned char>& heel, const std::vector<unsigned char>& toe,
                               const std::vector<unsigned char>& stepping,
                               std::vector<double>& lowering) const {
    const int frames = static_cast<int>(blended.size());
    std::vector<FootTarget> targets(blended.size());
    std::vector<unsigned char> fixed(blended.size(), 0);
    for (int begin = 0; begin < frames;) {
      if (!heel[begin] && !toe[begin]) {
        ++begin;
        continue;
      }
      int end = begin;
      while (end < frames && (heel[end] || toe[end])) ++end;
      plan_contact(begin, end, heel, toe, pins_of(begin, end, heel, toe), targets, fixed, lowering);
      begin = end;
    }
    ease_between_pins(fixed, stepping, targets);
    return targets;
  }

  bool has_toe() const { return leg.toe >= 0; }
  const core::Vec3& ankle(int f) const { return blended[f].positions[leg.ankle]; }
  core::Vec3 foot(int f) const {
    return has_toe() ? core::Vec3(blended[f].positions[leg.toe] - ankle(f)) : core::Vec3::Zero();
  }

  // The ankle→toe vector pointing along `direction` on the floor with the
  // toe at its planted height when the ankle is at its own.
  core::Vec3 flat_foot(const core::Vec2& direction) const {
    const double rise = toe_floor - ankle_floor;
    const double along = std::sqrt(std::max(0.0, foot_length * foot_length - rise * rise));
    return {along * direction.x(), along * direction.y(), rise};
  }

  // The turn about the vertical that points `foot_vector` along `direction`.
  static core::Quat yaw_toward(const core::Vec3& foot_vector, const core::Vec2& direction) {
    const core::Vec2 along = foot_vector.head<2>();
    if (along.squaredNorm() < 1e-12) return core::Quat::Identity();
    const double angle =
        std::atan2(along.x() * direction.y() - along.y() * direction.x(), along.dot(direction));
    return core::Quat(Eigen::AngleAxisd(angle, core::Vec3::UnitZ()));
  }

  // The contact's pins, from the blended foot over the whole contact: its
  // mean direction (over flat frames if any), the heel's mean place, and the
  // toe a flat foot's length ahead of it.
  Pins pins_of(int begin, int end, const std::vector<unsigned char>& heel,
               const std::vector<unsigned char>& toe) const {
    core::Vec2 direction = core::Vec2::Zero(), heel_sum = core::Vec2::Zero(), toe_sum = core::Vec2::Zero();
    int heel_frames = 0, toe_frames = 0;
    bool any_flat = false;
    for (int f = begin; f < end; ++f) any_flat = any_flat || (heel[f] && toe[f]);
    for (int f = begin; f < end; ++f) {
      const core::Vec2 along = foot(f).head<2>();
      if ((!any_flat || (heel[f] && toe[f])) && along.squaredNorm() > 1e-12) direction += along.normalized();
      if (heel[f]) {
        heel_sum += ankle(f).head<2>();
        ++heel_frames;
      }
      if (toe[f]) {
        toe_sum += ankle(f).head<2>() + foot(f).head<2>();
        ++toe_frames;
      }
    }
    Pins pins;
    if (direction.squaredNorm() > 1e-12) pins.direction = direction.normalized();
    const core::Vec2 flat_along = flat_foot(pins.direction).head<2>();
    const core::Vec2 heel_pin = heel_frames > 0
                                    ? within_reach_of_hips(heel_sum / heel_frames, begin, end, heel)
                                    : core::Vec2(toe_sum / toe_frames - flat_along);
    pins.heel = core::Vec3(heel_pin.x(), heel_pin.y(), ankle_floor);
    pins.toe = core::Vec3(heel_pin.x() + flat_along.x(), heel_pin.y() + flat_along.y(), toe_floor);
    return pins;
  }

  // The heel pin nearest `mean` that every heel frame with the foot ahead of
  // the hip reaches within its soft reach, when there is one (alternating
  // projections onto the frames' discs on the floor); `mean` otherwise. A
  // pin at the mean lies a few centimetres from the captured heel at the
  // contact's ends, where a straight leg cannot reach it without the pelvis
  // coming down; behind the hip the heel peels off instead.
  core::Vec2 within_reach_of_hips(const core::Vec2& mean, int begin, int end,
                                  const std::vector<unsigned char>& heel) const {
    struct Disc {
      core::Vec2 centre;
      double radius;
    };
    std::vector<Disc> discs;
    for (int f = begin; f < end; ++f) {
      if (!heel[f]) continue;
      const WorldPose& world = blended[f];
      const core::Vec3& hip = world.positions[leg.hip];
      if ((ankle(f) - hip).dot(pelvis_forward(world, roles)) < 0.0) continue;
      const double reach =
          (world.positions[leg.knee] - hip).norm() + (ankle(f) - world.positions[leg.knee]).norm();
      const double soft = soft_reach(reach, (ankle(f) - hip).norm()) - kLoweringMargin;
      const double drop = hip.z() - ankle_floor;
      if (soft <= drop) return mean;
      discs.push_back({hip.head<2>(), std::sqrt(soft * soft - drop * drop)});
    }
    core::Vec2 pin = mean;
    for (int round = 0; round < 32; ++round) {
      bool inside = true;
      for (const Disc& disc : discs) {
        const core::Vec2 offset = pin - disc.centre;
        if (offset.norm() <= disc.radius) continue;
        inside = false;
        pin = disc.centre + offset * (disc.radius / offset.norm());
      }
      if (inside) return pin;
    }
    return mean;
  }

  void plan_contact(int begin, int end, const std::vector<unsigned char>& heel,
                    const std::vector<unsigned char>& toe, const Pins& pins, std::vector<FootTarget>& targets,
                    std::vector<unsigned char>& fixed, std::vector<double>& lowering) const {
    bool peeled = false, lifted = false;
    std::optional<core::Quat> flat_turn;  // the last flat frame's
    for (int f = begin; f < end; ++f) {
      const WorldPose& world = blended[f];
      const core::Vec3& hip = world.positions[leg.hip];
      const core::Vec3& knee = world.positions[leg.knee];
      const double reach = (knee - hip).norm() + (ankle(f) - knee).norm();
      const double soft = soft_reach(reach, (ankle(f) - hip).norm());
      const core::Vec3 foot_vector = foot(f);
      // What the contact asks of the pelvis's height before any peel: the
      // heel on its pin on heel frames, the toe on its pin with the captured
      // foot rotation otherwise, but the ankle never lower than the blend
      // has it before lowering. A heel strike's ankle is above the flat-foot
      // height (toe up), a heel about to peel has begun to rise; bringing
      // the pelvis down to pull them onto the flat pin bent every stance
      // knee (12.9° at its straightest against the sources' 2.3°).
      core::Vec3 wanted_ankle =
          heel[f] ? pins.heel
                  : core::Vec3(pins.toe -
                               flat_turn.value_or(yaw_toward(foot_vector, pins.direction)) * foot_vector);
      wanted_ankle.z() = std::max(wanted_ankle.z(), ankle(f).z() + lowered[f]);
      lowering[f] = std::max(lowering[f], lowering_to_reach(hip, wanted_ankle, soft - kLoweringMargin));
      bool h = heel[f] && !peeled;
      bool t = has_toe() && !lifted && (toe[f] || peeled);
      // Late in a stance, with the heel's pin behind the hip, the leg may no
      // longer reach it on the floor: the heel peels off and the toe carries
      // the foot until it leaves the floor too. (A heel strike ahead of the
      // hip on a straight leg is not late.)
      if (h && (pins.heel - hip).norm() > soft && (pins.heel - hip).dot(pelvis_forward(world, roles)) < 0.0) {
        peeled = true;
        h = false;
        t = has_toe() && !lifted;
      }
      FootTarget& target = targets[f];
      if (h && t) {
        target.ankle = pins.heel;
        target.turn = core::Quat::FromTwoVectors(foot_vector, flat_foot(pins.direction));
        flat_turn = target.turn;
      } else if (h) {
        // Heel strike to toe-down: the captured pitch, turned to the
        // contact's direction; a toe below the floor is turned up onto it.
        target.ankle = pins.heel;
        target.turn = yaw_toward(foot_vector, pins.direction);
        if (has_toe() && ankle_floor + (target.turn * foot_vector).z() < toe_floor) {
          target.turn = core::Quat::FromTwoVectors(foot_vector, flat_foot(pins.direction));
        }
      } else if (t) {
        // The ankle follows the captured foot rotation (with the last flat
        // turn) about the toe; where the leg would not reach, the heel rises
        // further about the toe, and where even that is out of reach the toe
        // leaves the floor for the rest of this contact.
        core::Quat turn = flat_turn.value_or(yaw_toward(foot_vector, pins.direction));
        core::Vec3 ankle_target = pins.toe - turn * foot_vector;
        if (ankle_target.z() < ankle_floor) {
          // A heel that would go through the floor (a toe planted before the
          // heel strikes): the foot lies flat instead.
          turn = core::Quat::FromTwoVectors(foot_vector, flat_foot(pins.direction));
          ankle_target = pins.heel;
        }
        if ((ankle_target - hip).norm() <= soft) {
          target.ankle = ankle_target;
          target.turn = turn;
        } else if (const auto pivoted = point_within_reach(hip, soft, pins.toe, foot_length, ankle_target)) {
          target.ankle = *pivoted;
          target.turn = core::Quat::FromTwoVectors(turn * foot_vector, pins.toe - *pivoted) * turn;
        } else {
          lifted = true;
          t = false;
        }
        if (t && f > begin && fixed[f - 1]) {
          // A heel still near the floor (in the blend) rolls up gradually
          // if the leg reaches, a little beyond the soft reach if need be
          // (the pelvis comes down for it on the next plan); higher up, it
          // catches up with the captured roll over a few frames.
          const bool low =
              ankle(f).z() + lowered[f] - std::min(ankle_floor, design_floor) < ContactThresholds{}.height;
          target =
              rolled_toward(targets[f - 1].ankle, pins.toe, low ? max_heel_step : kCatchUp * max_heel_step,
                            hip, soft + kRollingSlack * (reach - soft), target);
          lowering[f] = std::max(lowering[f], lowering_to_reach(hip, target.ankle, soft - kLoweringMargin));
        }
      }
      target.heel_pinned = h;
      target.toe_pinned = t;
      fixed[f] = h || t;
    }
  }

  // [m] how much the ankle must rise at fraction `u` of a swing from the pin
  // `from` to the pin `to` for the heel and the toe to clear the floor: a
  // step that travels leaves the floor, even a short one near a stop, where
  // the standing blend would otherwise drag the foot along it.
  double swing_lift(const FootTarget& target, int f, double u, const core::Vec3& from,
                    const core::Vec3& to) const {
    const double travel = (to - from).head<2>().norm();
    const double clearance =
        std::min(kSwingClearance, kSwingClearanceShare * travel) * std::sin(core::kPi * u);
    double lift = ankle_floor + clearance - target.ankle.z();
    if (has_toe()) lift = std::max(lift, toe_floor + clearance - (target.ankle + target.turn * foot(f)).z());
    return std::max(0.0, lift);
  }

  // Between pinned frames the correction of the ankle and the turn of the
  // foot go smoothly from one pinned frame's to the next's; before the first
  // and after the last they hold.
  // The turn that gives the foot of frame f the world rotation a fraction
  // `u` from its rotation on frame `from` to that on frame `to` (the blended
  // foot turns between them, so interpolating the turns would not).
  core::Quat world_turn(int from, int to, double u, int f, const std::vector<FootTarget>& targets) const {
    const core::Quat a = targets[from].turn * blended[from].rotations[leg.ankle];
    const core::Quat b = targets[to].turn * blended[to].rotations[leg.ankle];
    return (a.slerp(u, b) * blended[f].rotations[leg.ankle].inverse()).normalized();
  }

  // A settling step's swing goes from pin to pin in world space instead:
  // the blend's foot stands still or walks its own step there, and adding
  // its motion to the eased correction made the foot jump centimetres on
  // the swing's first and last frames.
  void ease_between_pins(const std::vector<unsigned char>& fixed, const std::vector<unsigned char>& stepping,
                         std::vector<FootTarget>& targets) const {
    const int frames = static_cast<int>(targets.size());
    const auto correction = [&](int f) -> core::Vec3 { return targets[f].ankle - ankle(f); };
    for (int begin = 0; begin < frames;) {
      if (fixed[begin]) {
        ++begin;
        continue;
      }
      int end = begin;
      while (end < frames && !fixed[end]) ++end;
      const int before = begin - 1;  // -1: none
      const int after = end < frames ? end : -1;
      const bool settling = std::any_of(stepping.begin() + begin, stepping.begin() + end,
                                        [](unsigned char s) { return s != 0; });
      for (int f = begin; f < end; ++f) {
        core::Vec3 shift = core::Vec3::Zero();
        core::Quat turn = core::Quat::Identity();
        if (before >= 0 && after >= 0) {
          const double u = core::smoothstep(static_cast<double>(f - before) / (after - before));
          shift = settling
                      ? core::Vec3((1.0 - u) * targets[before].ankle + u * targets[after].ankle - ankle(f))
                      : core::Vec3((1.0 - u) * correction(before) + u * correction(after));
          turn = settling ? world_turn(before, after, u, f, targets)
                          : targets[before].turn.slerp(u, targets[after].turn);
        } else if (before >= 0 || after >= 0) {
          const int held = before >= 0 ? before : after;
          shift = correction(held);
          turn = targets[held].turn;
        }
        targets[f].ankle = ankle(f) + shift;
        targets[f].turn = turn;
        if (before >= 0 && after >= 0) {
          const double u = static_cast<double>(f - before) / (after - before);
          targets[f].ankle.z() += swing_lift(targets[f], f, u, targets[before].ankle, targets[after].ankle);
        }
      }
      begin = end;
    }
  }
};

}  // namespace

void world_pose(const mocap::Skeleton& skeleton, const mocap::Pose& pose, WorldPose& world) {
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

FootLocker::FootLocker(const MotionLibrary& library, double fps)
    : skeleton_(&library.skeleton()),
      roles_(library.roles()),
      max_gap_frames_(std::max(1, static_cast<int>(std::lround(kMaxGap * fps)))),
      max_heel_step_(kHeelPeelSpeed * ContactThresholds{}.speed / fps),
      lowering_spread_frames_(std::max(1, static_cast<int>(std::lround(kLoweringSpread * fps)))),
      ankle_floor_height_(library.ankle_rest_height()),
      toe_floor_height_(library.toe_rest_height()) {}

void FootLocker::plan(const std::vector<WorldPose>& blended, const std::vector<FootPlant>& plants,
                      const std::vector<double>& lowered) {
  lowered_ = lowered;
  needed_lowering_.assign(blended.size(), 0.0);
  targets_[0] = plan_foot(roles_.left_leg, 0, blended, plants, lowered, needed_lowering_);
  targets_[1] = plan_foot(roles_.right_leg, 1, blended, plants, lowered, needed_lowering_);
}

std::vector<double> FootLocker::pelvis_lowering() const {
  // Each frame's need is spread over a smooth bump around it, the largest
  // bump covering a frame deciding, so the pelvis goes down and up smoothly.
  const int frames = static_cast<int>(needed_lowering_.size());
  std::vector<double> more(needed_lowering_.size(), 0.0);
  for (int g = 0; g < frames; ++g) {
    if (needed_lowering_[g] <= 0.0) continue;
    for (int f = std::max(0, g - lowering_spread_frames_);
         f <= std::min(frames - 1, g + lowering_spread_frames_); ++f) {
      const double c = std::cos(0.5 * std::numbers::pi * (f - g) / (lowering_spread_frames_ + 1.0));
      more[f] = std::max(more[f], needed_lowering_[g] * c * c);
    }
  }
  std::vector<double> total(more.size());
  for (int f = 0; f < frames; ++f) total[f] = std::min(kMaxLowering, lowered_[f] + more[f]);
  return total;
}

std::vector<FootTarget> FootLocker::plan_foot(const mocap::LegRoles& leg, int foot,
                                              const std::vector<WorldPose>& blended,
                                              const std::vector<FootPlant>& plants,
                                              const std::vector<double>& lowered,
                                              std::vector<double>& lowering) const {
  const std::size_t frames = blended.size();
  std::vector<unsigned char> heel(frames), toe(frames), stepping(frames);
  for (std::size_t f = 0; f < frames; ++f) {
    heel[f] = plants[f].heel[foot];
    toe[f] = leg.toe >= 0 && plants[f].toe[foot];
    stepping[f] = plants[f].stepping[foot];
  }
  close_gaps(heel, toe, max_gap_frames_);
  // The blend's ankle heights before lowering, which the DESIGN §5 contacts
  // are measured on.
  std::vector<double> heights(frames);
  for (std::size_t f = 0; f < frames; ++f) heights[f] = blended[f].positions[leg.ankle].z() + lowered[f];
  const FootPlanner planner{
      .leg = leg,
      .roles = roles_,
      .blended = blended,
      .lowered = lowered,
      .ankle_floor = ankle_floor_height_,
      .toe_floor = toe_floor_height_,
      .design_floor = planted_height(std::move(heights)),
      .max_heel_step = max_heel_step_,
      .foot_length = leg.toe >= 0 && frames > 0
                         ? (blended[0].positions[leg.toe] - blended[0].positions[leg.ankle]).norm()
                         : 0.0};
  return planner.plan(heel, toe, stepping, lowering);
}

void FootLocker::apply(int frame, const WorldPose& world, mocap::Pose& pose, FootLockStats& stats) const {
  lock_leg(roles_.left_leg, targets_[0][frame], world, pose, stats);
  lock_leg(roles_.right_leg, targets_[1][frame], world, pose, stats);
}

void FootLocker::lock_leg(const mocap::LegRoles& leg, const FootTarget& planned, const WorldPose& world,
                          mocap::Pose& pose, FootLockStats& stats) const {
  const core::Vec3& hip = world.positions[leg.hip];
  const core::Vec3& knee = world.positions[leg.knee];
  const core::Vec3& ankle = world.positions[leg.ankle];
  const bool pinned = planned.heel_pinned || planned.toe_pinned;
  if (pinned) ++stats.pinned_foot_frames;
  if ((planned.ankle - ankle).squaredNorm() < 1e-18 && planned.turn.vec().squaredNorm() < 1e-18) return;
  stats.max_correction = std::max(stats.max_correction, (planned.ankle - ankle).head<2>().norm());

  const double reach = (knee - hip).norm() + (ankle - knee).norm();
  const double soft = soft_reach(reach, (ankle - hip).norm());
  const core::Vec3 forward = pelvis_forward(world, roles_);
  core::Vec3 target = planned.ankle;
  // Soft reach: near full extension a target behind the hip is drawn in
  // smoothly instead of clamped, so the knee keeps a little bend rather than
  // the leg locking straight and snapping bent. Pinned targets behind the hip
  // are within it by construction, but for a rolling heel, allowed 0.3 of the
  // way to the full reach, which this draws in by a millimetre or so; ahead
  // of the hip (a heel strike on a straight leg) the leg may straighten.
  const double wanted = (target - hip).norm();
  if (wanted > soft && reach > soft && (target - hip).dot(forward) < 0.0) {
    const double eased = soft + (reach - soft) * (1.0 - std::exp(-(wanted - soft) / (reach - soft)));
    target = hip + (target - hip) * (eased / wanted);
  }
  // The pole: ahead of the knee along the pelvis's forward direction, where
  // knees bend; defined even for a straight leg.
  const core::Vec3 pole = knee + 0.5 * forward;
  const kinematics::TwoBoneIkSolution ik = kinematics::solve_two_bone_ik(hip, knee, ankle, target, pole);
  if (ik.clamped && pinned) ++stats.reach_clamped;

  // New local rotations from world-frame deltas. Joints between hip and knee
  // or knee and ankle keep their locals and so follow their parents.
  const auto& joints = skeleton_->joints;
  const auto parent_world = [&](int j) { return world.rotations[joints[j].parent]; };
  pose.rotations[leg.hip] =
      (parent_world(leg.hip).conjugate() * ik.upper * world.rotations[leg.hip]).normalized();
  const core::Quat knee_parent = ik.upper * parent_world(leg.knee);
  pose.rotations[leg.knee] = (knee_parent.conjugate() * ik.lower * world.rotations[leg.knee]).normalized();
  const core::Quat ankle_parent = ik.lower * parent_world(leg.ankle);
  // The foot keeps its captured rotation, turned by the lock.
  const core::Quat foot_world = planned.turn * world.rotations[leg.ankle];
  pose.rotations[leg.ankle] = (ankle_parent.conjugate() * foot_world).normalized();
}

}  // namespace eugene::locomotion
