#pragma once
// Analytic inverse kinematics for the 7-DOF human arm after Tolani, Goswami &
// Badler, "Real-time inverse kinematics techniques for anthropomorphic limbs",
// Graphical Models 62 (2000) (thesis 4.3.2.1, DESIGN §4 "Manipulation").
//
// The chain: shoulder (3-DOF spherical) – elbow (1-DOF hinge) – wrist (3-DOF
// spherical) – hand frame at a fixed offset from the wrist. Everything is in
// the *chain frame*, the frame of the shoulder's parent joint (the clavicle or
// chest): targets, the shoulder centre, cone axes of the shoulder limit.
//
// Solving a hand target (position and orientation):
//  1. the wrist centre follows from the target and the hand offset;
//  2. the elbow hinge angle follows from the shoulder–wrist distance alone
//     (law of cosines, closed form);
//  3. the elbow centre is then free on a circle around the shoulder→wrist
//     axis; its angle on that circle is the swivel angle φ;
//  4. for a given φ the shoulder rotation (it maps the rest shoulder→wrist
//     and shoulder→elbow directions onto the wanted ones) and then the wrist
//     rotation (whatever remains of the target orientation) are closed form,
//     so position and orientation are met exactly for every φ.
// mocap::Joint limits restrict φ (Tolani's observation): every shoulder and wrist
// limit, written as a function of φ, is a sinusoid a·cos φ + b·sin φ + c ≥ 0
// (twist bounds after a half-angle product, see arm_ik.cpp), which holds on
// exactly one arc of the circle whose ends are closed-form roots; the
// feasible φ set is the overlap of those six arcs (no scan, no bisection).
//
// Limits model (documented choice, see SwingTwistLimit): shoulder and wrist
// are limited by a swing cone on the bone direction plus a twist range about
// the bone, from the swing–twist decomposition; the elbow by a hinge range.
// Swing–twist has no gimbal lock anywhere near the arm's natural poses (an
// Euler decomposition of the shoulder locks with the arm hanging down).

#include <array>
#include <string>

#include "core/geometry.h"
#include "core/rng.h"

namespace eugene::kinematics {

using core::Quat;
using core::Transform;
using core::Vec3;

// Limit of a 3-DOF joint whose local rotation q turns a bone.
//  swing: the bone direction q·bone_axis, seen in the joint's parent frame,
//         must lie within cone_half_angle of cone_axis (a circular cone);
//  twist: measured on q · reference (reference = identity: on q itself):
//         that is swing ∘ twist with swing the shortest arc taking
//         t = reference⁻¹ · bone_axis to the bone and twist a rotation about t
//         by τ ∈ [twist_min, twist_max] (twist is undefined only when the bone
//         points exactly opposite t; keep such directions outside the cone).
struct SwingTwistLimit {
  Vec3 bone_axis = Vec3::UnitY();      // unit, joint's local frame: the bone at rest
  Vec3 cone_axis = Vec3::UnitY();      // unit, joint's parent frame
  double cone_half_angle = core::kPi;  // [rad] in (0, π]
  double twist_min = -core::kPi / 2;   // [rad] in (-π, π)
  double twist_max = core::kPi / 2;    // [rad] ≥ twist_min, in (-π, π)
  // The frame twist is measured from (joint's local frame): the twist of q
  // is that of q · reference about reference⁻¹ · bone_axis, so the same
  // anatomical limits hold whatever pose a skeleton's rest is in.
  Quat reference = Quat::Identity();
};

// Twist angle [rad, (-π, π]] of q about axis (unit) in the swing–twist sense.
double twist_angle(const Quat& q, const Vec3& axis);
// Angle [rad, 0..π] between q·limit.bone_axis and limit.cone_axis.
double swing_angle(const Quat& q, const SwingTwistLimit& limit);
// True when q keeps the limit, with `tolerance` [rad] of slack on each bound.
bool within_limit(const Quat& q, const SwingTwistLimit& limit, double tolerance = 0.0);

struct ArmChain {
  Vec3 shoulder = Vec3::Zero();   // [m, chain frame] shoulder joint centre
  Vec3 upper_arm = Vec3::Zero();  // [m, shoulder frame] shoulder → elbow at rest
  Vec3 forearm = Vec3::Zero();    // [m, elbow frame] elbow → wrist at rest
  Vec3 hand = Vec3::Zero();       // [m, wrist frame] wrist → hand frame origin
  // Elbow: the elbow's local rotation is a rotation about elbow_axis (unit,
  // elbow frame) by the hinge angle θ ∈ [elbow_min, elbow_max] [rad]. Over that
  // range the shoulder–wrist distance must change monotonically (validate()
  // checks), which makes θ a function of the distance.
  Vec3 elbow_axis = -Vec3::UnitZ();
  double elbow_min = 0.0;
  double elbow_max = core::deg_to_rad(150.0);
  SwingTwistLimit shoulder_limit;  // bone = upper arm; cone in the chain frame
  SwingTwistLimit wrist_limit;     // bone = the hand; cone in the elbow frame
  // φ = 0 puts the elbow on the side of swivel_reference (unit, chain frame;
  // "down" gives Tolani's elbow-down zero); φ grows right-handed about the
  // shoulder→wrist axis. When that axis is within ~0.06° of the reference,
  // swivel_fallback (unit, not parallel to the reference) takes its place —
  // φ's zero jumps there, a singularity no single reference can avoid.
  Vec3 swivel_reference = -Vec3::UnitZ();
  Vec3 swivel_fallback = -Vec3::UnitX();

  // Empty when usable, otherwise the reason.
  std::string validate() const;
};

enum class ArmIkStatus {
  kOk,
  kTooFar,            // the wrist centre is beyond the elbow's most extended limit
  kTooClose,          // the wrist centre is inside the elbow's most flexed limit
  kNoFeasibleSwivel,  // the elbow fits, but no swivel angle keeps shoulder and wrist in limits
};

const char* to_string(ArmIkStatus status);

struct ArmIkSolution {
  ArmIkStatus status = ArmIkStatus::kTooFar;
  bool within_limits = false;  // all joint limits hold (always true for kOk from solve_arm_ik)
  double swivel = 0.0;         // [rad, (-π, π]] φ used
  double elbow_angle = 0.0;    // [rad] hinge angle θ about ArmChain::elbow_axis
  // Local joint rotations: shoulder in the chain frame, elbow in the shoulder
  // frame, wrist in the elbow frame (unit quaternions).
  Quat shoulder = Quat::Identity();
  Quat elbow = Quat::Identity();
  Quat wrist = Quat::Identity();
  Vec3 elbow_position = Vec3::Zero();  // [m, chain frame]
  Vec3 wrist_position = Vec3::Zero();  // [m, chain frame]
};

// Arc [lo, hi] of feasible swivel angles [rad]: lo in [-π, π], lo ≤ hi ≤ lo + 2π
// (an arc across ±π has hi > π; the full circle is [-π, π]).
struct SwivelInterval {
  double lo = 0.0, hi = 0.0;
  bool contains(double swivel) const;  // any representative of the angle
};

struct SwivelRange {
  ArmIkStatus status = ArmIkStatus::kTooFar;  // kOk when count > 0
  double elbow_angle = 0.0;                   // [rad] θ, valid unless kTooFar/kTooClose
  int count = 0;                              // feasible arcs, sorted by lo
  std::array<SwivelInterval, 8> intervals{};  // at most 6 (one per limit arc)
  bool full_circle() const { return count == 1 && intervals[0].hi - intervals[0].lo >= 2 * core::kPi; }
};

// The feasible swivel set for a hand target [chain frame] (exact up to
// rounding; each interval's ends are roots of a limit's sinusoid).
SwivelRange feasible_swivel(const ArmChain& chain, const Transform& target);

// Solution for the hand target [chain frame] at the feasible swivel angle
// closest to preferred_swivel [rad] (e.g. 0 for elbow-down, or the previous
// frame's φ for continuity). An interval end is moved 1e-9 rad inside so the
// limit holds after rounding. With kNoFeasibleSwivel the returned rotations
// are the (out-of-limits) solution at the preferred angle, for callers that
// would rather clamp than fail. Continuity: preferring the previous φ follows
// the feasible arc holding it; only when that arc vanishes does φ jump (to
// the nearest remaining arc).
ArmIkSolution solve_arm_ik(const ArmChain& chain, const Transform& target, double preferred_swivel);

// Solution at exactly this swivel angle [rad], limits or not: status reports
// reach only (kOk, kTooFar, kTooClose), within_limits whether φ is feasible.
ArmIkSolution solve_arm_ik_at_swivel(const ArmChain& chain, const Transform& target, double swivel);

// Forward kinematics of the chain: the hand frame [chain frame] for local
// rotations as in ArmIkSolution; elbow and wrist centres are returned through
// the optional pointers [m, chain frame].
Transform arm_forward_kinematics(const ArmChain& chain, const Quat& shoulder, double elbow_angle,
                                 const Quat& wrist, Vec3* elbow_position = nullptr,
                                 Vec3* wrist_position = nullptr);

// The hinge angle [rad] at which the arm is most extended (shoulder–wrist
// distance largest): anatomical flexion is measured from it.
double elbow_straight_angle(const ArmChain& chain);

// True when all three joints keep their limits, with `tolerance` [rad] of slack.
bool within_limits(const ArmChain& chain, const Quat& shoulder, double elbow_angle, const Quat& wrist,
                   double tolerance = 0.0);

// A configuration of the chain's joints (local rotations as in ArmIkSolution).
struct ArmConfiguration {
  Quat shoulder = Quat::Identity();
  double elbow_angle = 0.0;  // [rad]
  Quat wrist = Quat::Identity();
};

// A random configuration within the limits: bone directions uniform over each
// cone's solid angle, twists and the hinge angle uniform over their ranges.
ArmConfiguration random_arm_configuration(const ArmChain& chain, core::Rng& rng);

// The swivel angle [rad, (-π, π]] of an elbow centre [m, chain frame] for a
// wrist centre [m, chain frame], as solve_arm_ik measures it.
double swivel_of(const ArmChain& chain, const Vec3& elbow_position, const Vec3& wrist_position);

}  // namespace eugene::kinematics
