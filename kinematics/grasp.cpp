#include "kinematics/grasp.h"

#include <algorithm>

namespace eugene::kinematics {

core::Mat3 grasp_to_hand(const SkeletonArm& arm) {
  core::Vec3 fingers = arm.chain.hand.norm() > 1e-9 ? arm.chain.hand : arm.chain.forearm;
  fingers.normalize();
  core::Vec3 palm = -core::Vec3::UnitZ();
  palm = (palm - palm.dot(fingers) * fingers);
  // A hand pointing straight down at rest has no "down" palm: use forward.
  if (palm.norm() < 1e-6) palm = core::Vec3::UnitX() - core::Vec3::UnitX().dot(fingers) * fingers;
  palm.normalize();
  core::Mat3 columns;
  columns.col(0) = fingers;
  columns.col(1) = palm.cross(fingers);
  columns.col(2) = palm;
  return columns;
}

namespace {

// The IK target [chain frame] for a palm frame [world], the chain frame [world] given.
core::Transform target_in_chain(const SkeletonArm& arm, const core::Transform& chain_world,
                                const core::Transform& palm_world) {
  core::Transform wrist_world = palm_world;
  wrist_world.linear() = palm_world.linear() * grasp_to_hand(arm).transpose();
  return chain_world.inverse() * wrist_world;
}

constexpr double kSwivelReturn = 0.02;  // [rad per frame]

ArmIkSolution solve(const ArmChain& chain, const core::Transform& target, double swivel, bool exact) {
  return exact ? solve_arm_ik_at_swivel(chain, target, swivel) : solve_arm_ik(chain, target, swivel);
}

bool reached(ArmIkStatus status) {
  return status != ArmIkStatus::kTooFar && status != ArmIkStatus::kTooClose;
}

GraspResult solve_target(const SkeletonArm& arm, const mocap::Skeleton& skeleton,
                         const core::Transform& palm_world, const core::Transform& target,
                         double preferred_swivel, mocap::Pose& pose, bool exact) {
  ArmIkSolution solution = solve(arm.chain, target, preferred_swivel, exact);
  GraspResult result;
  result.status = solution.status;
  if (!reached(solution.status)) {
    // Out of reach: the palm goes as far as it can along the line from the
    // shoulder, so the miss is small, visible and measured (never a T-pose).
    // The reachable points of that line are one interval of t (target at
    // t = 1); bisection finds its end nearest the target, on the predicate
    // "not too close" (or "not too far"), which is monotone in t wherever
    // the interval lies.
    const ArmIkStatus side = solution.status;
    // Too close: the far end of the search lies beyond the arm's full length.
    const double length = arm.chain.upper_arm.norm() + arm.chain.forearm.norm() + arm.chain.hand.norm();
    const double distance = (target.translation() - arm.chain.shoulder).norm();
    double inside = side == ArmIkStatus::kTooFar ? 0.0 : std::max(4.0, 2 * length / distance);
    double outside = 1.0;
    core::Transform moved = target;
    const auto at = [&](double t) {
      moved.translation() = arm.chain.shoulder + t * (target.translation() - arm.chain.shoulder);
      return solve(arm.chain, moved, preferred_swivel, exact);
    };
    for (int i = 0; i < 40; ++i) {
      const double t = 0.5 * (inside + outside);
      (at(t).status == side ? outside : inside) = t;
    }
    if (const ArmIkSolution end = at(inside); reached(end.status)) solution = end;
  }
  result.swivel = solution.swivel;
  write_arm_pose(arm, solution, pose);
  result.error = (hand_frame(arm, skeleton, pose).translation() - palm_world.translation()).norm();
  return result;
}

}  // namespace

core::Transform hand_target(const SkeletonArm& arm, const mocap::Skeleton& skeleton, const mocap::Pose& pose,
                            const core::Transform& palm_world) {
  return target_in_chain(arm, chain_frame(arm, skeleton, pose), palm_world);
}

GraspResult solve_grasp(const SkeletonArm& arm, const mocap::Skeleton& skeleton,
                        const core::Transform& palm_world, double preferred_swivel, mocap::Pose& pose,
                        bool exact) {
  return solve_target(arm, skeleton, palm_world, hand_target(arm, skeleton, pose, palm_world),
                      preferred_swivel, pose, exact);
}

GraspResult follow_grasp(const SkeletonArm& arm, const mocap::Skeleton& skeleton,
                         const core::Transform& palm_world, const core::Vec3& previous_elbow,
                         mocap::Pose& pose) {
  const core::Transform chain_world = chain_frame(arm, skeleton, pose);
  const core::Transform target = target_in_chain(arm, chain_world, palm_world);
  const core::Vec3 wrist = target * (-arm.chain.hand);
  const core::Vec3 elbow = chain_world.inverse() * previous_elbow;
  // Continuity first, then a slow return toward elbow-down (swivel 0), the
  // tucked elbow people carry with, so a swivel that tuning or a turn pushed
  // outward does not stay there.
  const double previous = swivel_of(arm.chain, elbow, wrist);
  const double toward_down = std::clamp(-previous, -kSwivelReturn, kSwivelReturn);
  return solve_target(arm, skeleton, palm_world, target, previous + toward_down, pose, false);
}

}  // namespace eugene::kinematics
