#include "kinematics/two_bone_ik.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/rng.h"

namespace eugene::kinematics {
namespace {

using core::Quat;
using core::Vec3;

struct Leg {
  core::Vec3 hip, knee, ankle;
};

// A bent leg pointing down with the knee forward (+X).
Leg bent_leg() { return {core::Vec3(0, 0, 1.0), core::Vec3(0.1, 0.0, 0.55), core::Vec3(0.0, 0.0, 0.1)}; }

double distance_to_plane(const core::Vec3& p, const core::Vec3& a, const core::Vec3& b, const core::Vec3& c) {
  const core::Vec3 normal = (b - a).cross(c - a).normalized();
  return std::abs((p - a).dot(normal));
}

TEST(TwoBoneIk, ReachesReachableTargetsExactlyAndKeepsBoneLengths) {
  const Leg leg = bent_leg();
  const double l1 = (leg.knee - leg.hip).norm();
  const double l2 = (leg.ankle - leg.knee).norm();
  core::Rng rng(7);
  int solved = 0;
  for (int i = 0; i < 500; ++i) {
    const core::Vec3 target =
        leg.hip + core::Vec3(rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6), rng.uniform(-0.95, 0.2));
    const double d = (target - leg.hip).norm();
    if (d > l1 + l2 - 1e-6 || d < std::abs(l1 - l2) + 1e-6) continue;
    const TwoBoneIkSolution s = solve_two_bone_ik(leg.hip, leg.knee, leg.ankle, target, leg.knee);
    EXPECT_FALSE(s.clamped);
    EXPECT_LT((s.end - target).norm(), 1e-9) << "target " << target.transpose();
    EXPECT_NEAR((s.mid - leg.hip).norm(), l1, 1e-9);
    EXPECT_NEAR((s.end - s.mid).norm(), l2, 1e-9);
    // The returned rotations move the bones where the positions say.
    EXPECT_LT((leg.hip + s.upper * (leg.knee - leg.hip) - s.mid).norm(), 1e-9);
    EXPECT_LT((s.mid + s.lower * (leg.ankle - leg.knee) - s.end).norm(), 1e-9);
    ++solved;
  }
  EXPECT_GT(solved, 100);
}

TEST(TwoBoneIk, KeepsTheKneeInThePolePlaneOnThePoleSide) {
  const Leg leg = bent_leg();
  const core::Vec3 pole = leg.hip + core::Vec3(1.0, 0.3, -0.4);
  for (const core::Vec3& offset :
       {core::Vec3(0.2, 0.1, -0.7), core::Vec3(-0.2, 0.05, -0.8), core::Vec3(0.0, -0.3, -0.6)}) {
    const core::Vec3 target = leg.hip + offset;
    const TwoBoneIkSolution s = solve_two_bone_ik(leg.hip, leg.knee, leg.ankle, target, pole);
    EXPECT_LT(distance_to_plane(s.mid, leg.hip, target, pole), 1e-9);
    // Same side of the hip→target line as the pole.
    const core::Vec3 dir = (target - leg.hip).normalized();
    const core::Vec3 knee_perp = (s.mid - leg.hip) - (s.mid - leg.hip).dot(dir) * dir;
    const core::Vec3 pole_perp = (pole - leg.hip) - (pole - leg.hip).dot(dir) * dir;
    EXPECT_GT(knee_perp.dot(pole_perp), 0.0);
  }
}

TEST(TwoBoneIk, ClampsUnreachableTargetsAtFullExtension) {
  const Leg leg = bent_leg();
  const double l1 = (leg.knee - leg.hip).norm();
  const double l2 = (leg.ankle - leg.knee).norm();
  const core::Vec3 target = leg.hip + core::Vec3(0.3, 0.2, -2.0);
  const TwoBoneIkSolution s = solve_two_bone_ik(leg.hip, leg.knee, leg.ankle, target, leg.knee);
  EXPECT_TRUE(s.clamped);
  EXPECT_NEAR((s.end - leg.hip).norm(), l1 + l2, 1e-9);
  EXPECT_NEAR((s.mid - leg.hip).norm(), l1, 1e-9);
  EXPECT_NEAR((s.end - s.mid).norm(), l2, 1e-9);
  // On the hip→target ray: the closest reachable point.
  const core::Vec3 dir = (target - leg.hip).normalized();
  EXPECT_LT((s.end - (leg.hip + (l1 + l2) * dir)).norm(), 1e-9);
}

TEST(TwoBoneIk, ALegAlreadyOnTargetIsLeftAsItIs) {
  const Leg leg = bent_leg();
  const TwoBoneIkSolution s = solve_two_bone_ik(leg.hip, leg.knee, leg.ankle, leg.ankle, leg.knee);
  EXPECT_LT((s.mid - leg.knee).norm(), 1e-9);
  EXPECT_LT((s.end - leg.ankle).norm(), 1e-9);
  EXPECT_LT(core::rotation_angle_between(s.upper, core::Quat::Identity()), 1e-7);
  EXPECT_LT(core::rotation_angle_between(s.lower, core::Quat::Identity()), 1e-7);
}

TEST(TwoBoneIk, StraightLegBendsTowardThePole) {
  const core::Vec3 hip(0, 0, 1), knee(0, 0, 0.5), ankle(0, 0, 0);
  const core::Vec3 pole(0.0, 0.5, 0.5);  // bend toward +Y
  const TwoBoneIkSolution s = solve_two_bone_ik(hip, knee, ankle, core::Vec3(0, 0, 0.2), pole);
  EXPECT_LT((s.end - core::Vec3(0, 0, 0.2)).norm(), 1e-9);
  EXPECT_GT(s.mid.y(), 0.1);
  EXPECT_NEAR(s.mid.x(), 0.0, 1e-9);
}

}  // namespace
}  // namespace eugene::kinematics
