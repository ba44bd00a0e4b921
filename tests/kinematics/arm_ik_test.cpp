#include "kinematics/arm_ik.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/rng.h"
#include "kinematics/arm_skeleton.h"
#include "locomotion/locomotion.h"
#include "locomotion/motion_library.h"
#include "mocap/bvh.h"
#include "mocap/roles.h"
#include "tests/support/test_paths.h"
#include "tools/gaitgen/mannequin.h"

namespace eugene::kinematics {
namespace {

using core::kPi;

// Rotation angle [rad] between two rotations, accurate near zero (acos of a
// dot product is not: it cannot resolve angles below ~1e-8).
double angle_between(const Quat& a, const Quat& b) {
  const Quat d = a.conjugate() * b;
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

double angle_between(const core::Mat3& a, const core::Mat3& b) { return angle_between(Quat(a), Quat(b)); }

Quat random_rotation(core::Rng& rng) {
  return Quat(rng.normal(), rng.normal(), rng.normal(), rng.normal()).normalized();
}

struct Mannequin {
  mocap::Skeleton skeleton;
  SkeletonArm left, right;
  // Laid out on the project's library's standing pose instead of the rest
  // (limits with a twist reference and turned cones).
  SkeletonArm standing_left, standing_right;
};

const Mannequin& mannequin() {
  static const Mannequin m = [] {
    Mannequin out;
    out.skeleton = gaitgen::mannequin_skeleton(gaitgen::mannequin_dims());
    const auto roles = mocap::find_roles(out.skeleton);
    EXPECT_TRUE(roles.has_value());
    auto left = make_skeleton_arm(out.skeleton, *roles, ArmSide::kLeft);
    auto right = make_skeleton_arm(out.skeleton, *roles, ArmSide::kRight);
    EXPECT_TRUE(left.has_value()) << (left ? "" : left.error().what());
    EXPECT_TRUE(right.has_value()) << (right ? "" : right.error().what());
    out.left = *left;
    out.right = *right;
    const auto library = locomotion::MotionLibrary::load(testing::source_dir() / "assets" / "motion");
    EXPECT_TRUE(library.has_value()) << (library ? "" : library.error().what());
    locomotion::Trajectory still;
    still.fps = 30.0;
    still.samples.resize(2);
    const auto standing = locomotion::animate_locomotion(still, *library);
    EXPECT_TRUE(standing.has_value());
    const mocap::Pose* pose = &standing->clip.frames.front();
    out.standing_left = *make_skeleton_arm(library->skeleton(), library->roles(), ArmSide::kLeft, {}, pose);
    out.standing_right = *make_skeleton_arm(library->skeleton(), library->roles(), ArmSide::kRight, {}, pose);
    return out;
  }();
  return m;
}

struct Target {
  Transform hand;  // [chain frame]
  double swivel;   // of the configuration that produced it
  ArmConfiguration configuration;
};

Target random_target(const ArmChain& chain, core::Rng& rng) {
  Target t;
  t.configuration = random_arm_configuration(chain, rng);
  Vec3 elbow, wrist;
  t.hand = arm_forward_kinematics(chain, t.configuration.shoulder, t.configuration.elbow_angle,
                                  t.configuration.wrist, &elbow, &wrist);
  t.swivel = swivel_of(chain, elbow, wrist);
  return t;
}

void expect_reached(const ArmChain& chain, const ArmIkSolution& s, const Transform& target, double tol) {
  const Transform fk = arm_forward_kinematics(chain, s.shoulder, s.elbow_angle, s.wrist);
  EXPECT_LE((fk.translation() - target.translation()).norm(), tol);
  EXPECT_LE(angle_between(fk.linear(), target.linear()), tol);
}

TEST(ArmIk, MannequinChainsFollowTheMannequinsConventions) {
  const Mannequin& m = mannequin();
  const mocap::Skeleton& s = m.skeleton;
  EXPECT_EQ(m.left.parent, s.find("clavicle_l"));
  EXPECT_EQ(m.right.wrist, s.find("wrist_r"));
  EXPECT_EQ(m.left.chain.validate(), "");
  EXPECT_EQ(m.right.chain.validate(), "");
  // Elbow flexion about local -Z (left) and +Z (right), 0 straight (tools/gaitgen/mannequin.h).
  EXPECT_LT((m.left.chain.elbow_axis - Vec3(0, 0, -1)).norm(), 1e-12);
  EXPECT_LT((m.right.chain.elbow_axis - Vec3(0, 0, 1)).norm(), 1e-12);
  EXPECT_NEAR(m.left.chain.elbow_min, 0.0, 1e-12);
  EXPECT_NEAR(m.left.chain.upper_arm.norm(), 0.186 * 1.75, 1e-12);
  EXPECT_NEAR(m.left.chain.hand.norm(), 0.108 * 1.75, 1e-12);
  // Shoulder cone from assets/mannequin/mannequin.yaml: arm down and overhead
  // inside, full extension (60°) and adduction (30°) from arm-down on the rim.
  for (const SkeletonArm* arm : {&m.left, &m.right}) {
    const double y = arm == &m.left ? 1.0 : -1.0;
    const SwingTwistLimit& limit = arm->chain.shoulder_limit;
    auto swing_to = [&](const Vec3& dir) {
      return swing_angle(Quat::FromTwoVectors(limit.bone_axis, dir.normalized()), limit);
    };
    EXPECT_LT(swing_to(Vec3(0, 0, -1)), limit.cone_half_angle);
    EXPECT_LT(swing_to(Vec3(0, 0, 1)), limit.cone_half_angle);
    const double e = core::deg_to_rad(60.0), d = core::deg_to_rad(30.0);
    EXPECT_NEAR(swing_to(Vec3(-std::sin(e), 0, -std::cos(e))), limit.cone_half_angle, 1e-12);
    EXPECT_NEAR(swing_to(Vec3(0, -y * std::sin(d), -std::cos(d))), limit.cone_half_angle, 1e-12);
    EXPECT_GT(swing_to(Vec3(-std::sin(e + 0.2), 0, -std::cos(e + 0.2))), limit.cone_half_angle);
  }
  // The rest pose (T-pose) is inside the limits.
  EXPECT_TRUE(within_limits(m.left.chain, Quat::Identity(), 0.0, Quat::Identity()));
  EXPECT_TRUE(within_limits(m.right.chain, Quat::Identity(), 0.0, Quat::Identity()));
}

// 100,000 targets from forward kinematics of random configurations within the
// limits, each solved from a random preferred swivel angle.
TEST(ArmIk, ReachesEveryReachableTargetExactlyWithinLimits) {
  const Mannequin& m = mannequin();
  core::Rng rng(20000713);
  int reached = 0, kept_preferred = 0;
  double worst_position = 0.0, worst_angle = 0.0;
  constexpr int kTargets = 100000;
  for (int i = 0; i < kTargets; ++i) {
    const SkeletonArm* arms[] = {&m.left, &m.right, &m.standing_left, &m.standing_right};
    const ArmChain& chain = arms[i % 4]->chain;
    const Target t = random_target(chain, rng);
    const double preferred = rng.uniform(-kPi, kPi);
    const ArmIkSolution s = solve_arm_ik(chain, t.hand, preferred);
    if (s.status != ArmIkStatus::kOk) {
      ADD_FAILURE() << "target " << i << ": " << to_string(s.status);
      continue;
    }
    const Transform fk = arm_forward_kinematics(chain, s.shoulder, s.elbow_angle, s.wrist);
    const double position = (fk.translation() - t.hand.translation()).norm();
    const double angle = angle_between(fk.linear(), t.hand.linear());
    worst_position = std::max(worst_position, position);
    worst_angle = std::max(worst_angle, angle);
    const bool ok = position <= 1e-9 && angle <= 1e-9 && s.within_limits &&
                    within_limits(chain, s.shoulder, s.elbow_angle, s.wrist, 1e-9);
    if (!ok) ADD_FAILURE() << "target " << i << ": position " << position << " angle " << angle;
    reached += ok;
    kept_preferred += std::abs(core::wrap_angle(s.swivel - preferred)) < 1e-12;
  }
  EXPECT_EQ(reached, kTargets);
  EXPECT_LE(worst_position, 1e-9);
  EXPECT_LE(worst_angle, 1e-9);
  // Both paths ran: preferred angle feasible, and moved to the feasible set.
  EXPECT_GT(kept_preferred, kTargets / 20);
  EXPECT_LT(kept_preferred, kTargets - kTargets / 20);
}

// The analytic feasible set agrees with a dense scan judged by the joint
// angles themselves, and the solver picks its point nearest the preferred angle.
TEST(ArmIk, FeasibleSwivelSetMatchesADenseScanOfTheJointLimits) {
  core::Rng rng(5);
  constexpr int kScan = 3600;
  for (int i = 0; i < 300; ++i) {
    const ArmChain& chain = (i % 2 == 0 ? mannequin().left : mannequin().standing_right).chain;
    const Target t = random_target(chain, rng);
    const SwivelRange range = feasible_swivel(chain, t.hand);
    ASSERT_EQ(range.status, ArmIkStatus::kOk);
    int disagreements = 0;
    double nearest_scan = 2 * kPi;
    const double preferred = rng.uniform(-kPi, kPi);
    for (int k = 0; k < kScan; ++k) {
      const double phi = -kPi + 2 * kPi * (k + 0.5) / kScan;
      const ArmIkSolution s = solve_arm_ik_at_swivel(chain, t.hand, phi);
      const bool in_limits = within_limits(chain, s.shoulder, s.elbow_angle, s.wrist);
      EXPECT_EQ(s.within_limits, in_limits) << "phi " << phi;
      bool in_range = false, near_end = false;
      for (int j = 0; j < range.count; ++j) {
        in_range |= range.intervals[j].contains(phi);
        near_end |= std::abs(core::wrap_angle(phi - range.intervals[j].lo)) < 1e-6 ||
                    std::abs(core::wrap_angle(phi - range.intervals[j].hi)) < 1e-6;
      }
      if (!near_end && in_range != in_limits) ++disagreements;
      if (in_limits) nearest_scan = std::min(nearest_scan, std::abs(core::wrap_angle(phi - preferred)));
    }
    EXPECT_EQ(disagreements, 0) << "target " << i;
    bool contains_true_swivel = false;
    for (int j = 0; j < range.count; ++j) contains_true_swivel |= range.intervals[j].contains(t.swivel);
    EXPECT_TRUE(contains_true_swivel) << "target " << i;
    const ArmIkSolution s = solve_arm_ik(chain, t.hand, preferred);
    ASSERT_EQ(s.status, ArmIkStatus::kOk);
    EXPECT_LE(std::abs(core::wrap_angle(s.swivel - preferred)), nearest_scan + 1e-9) << "target " << i;
  }
}

TEST(ArmIk, ReportsUnreachableTargets) {
  const ArmChain& chain = mannequin().left.chain;
  const double l1 = chain.upper_arm.norm(), l2 = chain.forearm.norm();
  const double reach = l1 + l2;
  const double fold = std::sqrt(l1 * l1 + l2 * l2 + 2 * l1 * l2 * std::cos(chain.elbow_max));
  core::Rng rng(11);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 dir = Vec3(rng.normal(), rng.normal(), rng.normal()).normalized();
    const Quat orientation = random_rotation(rng);
    auto hand_at = [&](double wrist_distance) {
      Transform t = Transform::Identity();
      t.linear() = orientation.toRotationMatrix();
      t.translation() = chain.shoulder + wrist_distance * dir + t.linear() * chain.hand;
      return t;
    };
    EXPECT_EQ(solve_arm_ik(chain, hand_at(reach * (1 + 1e-9) + rng.uniform(0, 1)), 0).status,
              ArmIkStatus::kTooFar);
    EXPECT_EQ(solve_arm_ik(chain, hand_at(fold * (1 - 1e-9) * rng.uniform()), 0).status,
              ArmIkStatus::kTooClose);
    EXPECT_EQ(feasible_swivel(chain, hand_at(reach * 1.5)).status, ArmIkStatus::kTooFar);
    // Reachable distance, but the hand bent back toward the shoulder beyond
    // the wrist cone for every swivel angle.
    const double d = std::sqrt(l1 * l1 + l2 * l2 + 2 * l1 * l2 * std::cos(0.5));
    Transform back = Transform::Identity();
    back.linear() = Quat::FromTwoVectors(chain.wrist_limit.bone_axis, -dir).toRotationMatrix();
    back.translation() = chain.shoulder + d * dir + back.linear() * chain.hand;
    const ArmIkSolution s = solve_arm_ik(chain, back, 0);
    EXPECT_EQ(s.status, ArmIkStatus::kNoFeasibleSwivel);
    EXPECT_FALSE(s.within_limits);
    EXPECT_EQ(feasible_swivel(chain, back).count, 0);
  }
}

TEST(ArmIk, SolutionAtARequestedSwivelPutsTheElbowOnTheCircleAtThatAngle) {
  const ArmChain& chain = mannequin().right.chain;
  core::Rng rng(3);
  const double l1 = chain.upper_arm.norm(), l2 = chain.forearm.norm();
  for (int i = 0; i < 5000; ++i) {
    const Target t = random_target(chain, rng);
    const double phi = rng.uniform(-kPi, kPi);
    const ArmIkSolution s = solve_arm_ik_at_swivel(chain, t.hand, phi);
    ASSERT_EQ(s.status, ArmIkStatus::kOk);
    expect_reached(chain, s, t.hand, 1e-9);
    // On the circle: both bone lengths kept, fixed height along the axis.
    const Vec3 axis = (s.wrist_position - chain.shoulder).normalized();
    EXPECT_NEAR((s.elbow_position - chain.shoulder).norm(), l1, 1e-12);
    EXPECT_NEAR((s.wrist_position - s.elbow_position).norm(), l2, 1e-12);
    const ArmIkSolution other = solve_arm_ik_at_swivel(chain, t.hand, phi + 1.0);
    EXPECT_NEAR((s.elbow_position - chain.shoulder).dot(axis),
                (other.elbow_position - chain.shoulder).dot(axis), 1e-12);
    // At that angle, measured from the elbow-down reference.
    EXPECT_LT(std::abs(core::wrap_angle(swivel_of(chain, s.elbow_position, s.wrist_position) - phi)), 1e-9);
    EXPECT_NEAR(s.elbow_angle, t.configuration.elbow_angle, 1e-6);
    // φ = 0 is the elbow's lowest point on the circle (reference: down).
    const ArmIkSolution down = solve_arm_ik_at_swivel(chain, t.hand, 0.0);
    EXPECT_LE(down.elbow_position.z(), s.elbow_position.z() + 1e-12);
  }
}

// Preferring the previous φ tracks a feasible arc as it moves. A jump can
// only happen where the arc holding the previous φ vanishes, so the paths
// start on the arc of the configuration that produced them and stay within
// the limits throughout (then that arc never vanishes).
TEST(ArmIk, SmoothTargetPathGivesSmoothSwivelAndJointAngles) {
  const ArmChain& chain = mannequin().left.chain;
  core::Rng rng(17);
  int paths = 0;
  while (paths < 20) {
    // A smooth path: forward kinematics of configurations interpolated between
    // two random ones within the limits.
    const ArmConfiguration a = random_arm_configuration(chain, rng);
    const ArmConfiguration b = random_arm_configuration(chain, rng);
    constexpr int kSteps = 500;
    std::vector<Transform> targets;
    double first_swivel = 0.0;
    bool within = true;
    for (int k = 0; k <= kSteps && within; ++k) {
      const double u = static_cast<double>(k) / kSteps;
      const Quat shoulder = a.shoulder.slerp(u, b.shoulder), wrist = a.wrist.slerp(u, b.wrist);
      const double elbow_angle = (1 - u) * a.elbow_angle + u * b.elbow_angle;
      within = within_limits(chain, shoulder, elbow_angle, wrist);
      Vec3 elbow, wrist_centre;
      targets.push_back(arm_forward_kinematics(chain, shoulder, elbow_angle, wrist, &elbow, &wrist_centre));
      if (k == 0) first_swivel = swivel_of(chain, elbow, wrist_centre) + 0.3 * rng.uniform(-1, 1);
    }
    if (!within) continue;
    ++paths;
    ArmIkSolution previous = solve_arm_ik(chain, targets[0], first_swivel);
    ASSERT_EQ(previous.status, ArmIkStatus::kOk);
    double worst_swivel = 0, worst_joint = 0;
    for (int k = 1; k <= kSteps; ++k) {
      const ArmIkSolution s = solve_arm_ik(chain, targets[k], previous.swivel);
      ASSERT_EQ(s.status, ArmIkStatus::kOk);
      expect_reached(chain, s, targets[k], 1e-9);
      worst_swivel = std::max(worst_swivel, std::abs(core::wrap_angle(s.swivel - previous.swivel)));
      worst_joint =
          std::max({worst_joint, angle_between(s.shoulder, previous.shoulder),
                    angle_between(s.wrist, previous.wrist), std::abs(s.elbow_angle - previous.elbow_angle)});
      previous = s;
    }
    // Steps of the path are ~1/500 of a radian-scale motion.
    EXPECT_LT(worst_swivel, 0.05) << "path " << paths;
    EXPECT_LT(worst_joint, 0.05) << "path " << paths;
  }
}

// World targets through the skeleton: solve in the chain frame, write the
// pose, and forward kinematics of the whole skeleton puts the hand there.
void round_trip(const mocap::Skeleton& skeleton, const SkeletonArm& arm, std::uint64_t seed) {
  core::Rng rng(seed);
  for (int i = 0; i < 2000; ++i) {
    mocap::Pose pose = mocap::rest_pose(skeleton);
    // The torso moves the chain frame; arm joints start from random rotations.
    for (int j = 0; j < skeleton.size(); ++j)
      pose.rotations[j] = random_rotation(rng).slerp(0.8, Quat::Identity());
    pose.translations[0] += Vec3(rng.uniform(-5, 5), rng.uniform(-5, 5), 0);
    const Target t = random_target(arm.chain, rng);
    const Transform world_target = chain_frame(arm, skeleton, pose) * t.hand;
    const ArmIkSolution s =
        solve_arm_ik(arm.chain, chain_frame(arm, skeleton, pose).inverse() * world_target, 0.0);
    ASSERT_EQ(s.status, ArmIkStatus::kOk);
    write_arm_pose(arm, s, pose);
    const Transform hand = hand_frame(arm, skeleton, pose);
    EXPECT_LE((hand.translation() - world_target.translation()).norm(), 1e-9);
    EXPECT_LE(angle_between(hand.linear(), world_target.linear()), 1e-9);
    const std::vector<Transform> world = mocap::forward_kinematics(skeleton, pose);
    EXPECT_LE((world[arm.wrist].translation() - chain_frame(arm, skeleton, pose) * s.wrist_position).norm(),
              1e-9);
    EXPECT_LE((world[arm.wrist].translation() + world[arm.wrist].linear() * arm.chain.hand -
               world_target.translation())
                  .norm(),
              1e-9);
    // The elbow is written as a pure hinge about its axis.
    const Eigen::AngleAxisd elbow(pose.rotations[arm.elbow]);
    EXPECT_LT(std::abs(elbow.axis().cross(arm.chain.elbow_axis).norm() * elbow.angle()), 1e-9);
  }
}

TEST(ArmIk, RoundTripThroughTheMannequinsLocalRotations) {
  const Mannequin& m = mannequin();
  round_trip(m.skeleton, m.left, 1);
  round_trip(m.skeleton, m.right, 2);
}

// A captured-style skeleton: arms hanging in an A-pose, the rest elbow bent
// 20° forward, a wrist with two children instead of an End Site.
TEST(ArmIk, CapturedSkeletonWithBentRestElbowDrivesTheElbowAsAHinge) {
  mocap::Skeleton s;
  auto add = [&s](const char* name, const char* parent, Vec3 offset) {
    mocap::Joint j;
    j.name = name;
    j.parent = parent ? s.find(parent) : -1;
    j.offset = offset;
    s.joints.push_back(j);
  };
  add("Hips", nullptr, Vec3(0, 0, 1.0));
  add("Chest", "Hips", Vec3(0, 0, 0.35));
  add("Neck", "Chest", Vec3(0, 0, 0.2));
  const double bend = core::deg_to_rad(20.0);
  for (double y : {1.0, -1.0}) {
    const bool left = y > 0;
    add(left ? "LeftShoulder" : "RightShoulder", "Chest", Vec3(0, y * 0.05, 0.15));
    add(left ? "LeftArm" : "RightArm", left ? "LeftShoulder" : "RightShoulder", Vec3(0, y * 0.12, 0));
    add(left ? "LeftForeArm" : "RightForeArm", left ? "LeftArm" : "RightArm",
        0.29 * Vec3(0, y * std::sin(0.3), -std::cos(0.3)));
    add(left ? "LeftHand" : "RightHand", left ? "LeftForeArm" : "RightForeArm",
        0.25 *
            (std::cos(bend) * Vec3(0, y * std::sin(0.3), -std::cos(0.3)) + std::sin(bend) * Vec3::UnitX()));
    add(left ? "LeftFinger" : "RightFinger", left ? "LeftHand" : "RightHand", Vec3(0.02, y * 0.03, -0.08));
    add(left ? "LeftThumb" : "RightThumb", left ? "LeftHand" : "RightHand", Vec3(0.04, y * 0.01, -0.04));
  }
  mocap::JointRoles roles;
  roles.pelvis = s.find("Hips");
  roles.neck = s.find("Neck");
  roles.left_arm = {s.find("LeftShoulder"), s.find("LeftArm"), s.find("LeftForeArm"), s.find("LeftHand")};
  roles.right_arm = {s.find("RightShoulder"), s.find("RightArm"), s.find("RightForeArm"),
                     s.find("RightHand")};
  for (ArmSide side : {ArmSide::kLeft, ArmSide::kRight}) {
    const auto arm = make_skeleton_arm(s, roles, side);
    ASSERT_TRUE(arm.has_value()) << arm.error().what();
    // Hinge across the bend plane, the rest bend measured from straight.
    EXPECT_LT(std::abs(arm->chain.elbow_axis.dot(arm->chain.upper_arm)), 1e-12);
    EXPECT_LT(std::abs(arm->chain.elbow_axis.dot(arm->chain.forearm)), 1e-9);
    EXPECT_NEAR(arm->chain.elbow_min, -bend, 1e-9);
    EXPECT_NEAR((arm->chain.hand - Vec3(0.03, (side == ArmSide::kLeft ? 1 : -1) * 0.02, -0.06)).norm(), 0.0,
                1e-12);
    round_trip(s, *arm, 9);
  }
}

// Bandai Namco's skeleton rests lying along one axis with one arm along the
// spine and the other the opposite way, and stands through clavicle
// rotations of about 110°. Laid out on the library's standing pose, the
// anatomical limits hold its captured arms nearly everywhere, both sides
// alike (on its rest pose, half the frames of one arm fell outside).
TEST(ArmIk, CapturedArmsOfASkeletonRestingInNoHumanPoseKeepTheLimitsOnItsStandingPose) {
  EUGENE_REQUIRE_SHARED();
  const auto folder = testing::shared_dir() / "mocap" / "bandai-namco-2";
  const auto library = locomotion::MotionLibrary::load(folder);
  ASSERT_TRUE(library) << library.error().what();
  locomotion::Trajectory still;
  still.fps = 30.0;
  still.samples.resize(2);
  const auto standing = locomotion::animate_locomotion(still, *library);
  ASSERT_TRUE(standing) << standing.error().what();
  const auto bvh = mocap::read_bvh(folder / "dataset-2_walk_active_001.bvh");
  ASSERT_TRUE(bvh) << bvh.error().what();
  for (ArmSide side : {ArmSide::kLeft, ArmSide::kRight}) {
    const auto arm =
        make_skeleton_arm(library->skeleton(), library->roles(), side, {}, &standing->clip.frames.front());
    ASSERT_TRUE(arm) << arm.error().what();
    int within = 0;
    for (const mocap::Pose& pose : bvh->clip.frames) {
      within += within_limit(pose.rotations[arm->shoulder], arm->chain.shoulder_limit) &&
                within_limit(pose.rotations[arm->wrist], arm->chain.wrist_limit);
    }
    EXPECT_GE(within, 0.93 * bvh->clip.frame_count()) << (side == ArmSide::kLeft ? "left" : "right");
  }
}

TEST(ArmIk, RejectsChainsItCannotSolve) {
  ArmChain chain = mannequin().left.chain;
  EXPECT_EQ(chain.validate(), "");
  ArmChain through_fold = chain;
  through_fold.elbow_min = -0.5;  // passes through full extension
  EXPECT_NE(through_fold.validate(), "");
  ArmChain along_bone = chain;
  along_bone.elbow_axis = chain.upper_arm.normalized();
  EXPECT_NE(along_bone.validate(), "");
  const mocap::Skeleton& s = mannequin().skeleton;
  mocap::JointRoles roles = *mocap::find_roles(s);
  roles.left_arm.elbow = s.find("wrist_l");  // not a direct chain
  EXPECT_FALSE(make_skeleton_arm(s, roles, ArmSide::kLeft).has_value());
}

}  // namespace
}  // namespace eugene::kinematics
