#include "mocap/skeleton.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/geometry.h"
#include "core/rng.h"

namespace eugene::mocap {
namespace {

Joint make_joint(const std::string& name, int parent, const Vec3& offset) {
  Joint joint;
  joint.name = name;
  joint.parent = parent;
  joint.offset = offset;
  return joint;
}

// A branching skeleton: a root with a three-joint chain and a two-joint branch.
Skeleton branching_skeleton() {
  Skeleton s;
  s.joints = {make_joint("root", -1, {0, 0, 1}),      make_joint("a1", 0, {0.1, 0.2, 0.3}),
              make_joint("a2", 1, {0, 0, 0.4}),       make_joint("a3", 2, {0.3, -0.1, 0}),
              make_joint("b1", 0, {-0.2, 0.1, -0.1}), make_joint("b2", 4, {0, 0.5, 0})};
  return s;
}

Quat about(const Vec3& axis, double angle) { return Quat(Eigen::AngleAxisd(angle, axis.normalized())); }

TEST(Skeleton, FindAndChildren) {
  const Skeleton s = branching_skeleton();
  EXPECT_EQ(s.find("a2"), 2);
  EXPECT_EQ(s.find("A2"), -1);
  EXPECT_EQ(s.children(0), (std::vector<int>{1, 4}));
  EXPECT_TRUE(s.children(3).empty());
}

TEST(ForwardKinematics, RestPoseAddsTheOffsets) {
  const Skeleton s = branching_skeleton();
  const auto world = forward_kinematics(s, rest_pose(s));
  EXPECT_LE((world[3].translation() - Vec3(0.4, 0.1, 1.7)).norm(), 1e-15);
  EXPECT_LE((world[5].translation() - Vec3(-0.2, 0.6, 0.9)).norm(), 1e-15);
  for (const Transform& t : world) EXPECT_TRUE(t.linear().isIdentity(1e-15));
}

TEST(ForwardKinematics, PlanarArmReachesTheTextbookPositions) {
  // Two links of 0.5 m and 0.3 m turning about Z by θ1 and θ2: the tip lies at
  // (l1 cos θ1 + l2 cos(θ1+θ2), l1 sin θ1 + l2 sin(θ1+θ2)).
  Skeleton s;
  s.joints = {make_joint("shoulder", -1, {0, 0, 0}), make_joint("elbow", 0, {0.5, 0, 0}),
              make_joint("wrist", 1, {0.3, 0, 0})};
  Pose pose = rest_pose(s);
  const double t1 = 0.7, t2 = -1.9;
  pose.rotations[0] = about(Vec3::UnitZ(), t1);
  pose.rotations[1] = about(Vec3::UnitZ(), t2);
  const auto world = forward_kinematics(s, pose);
  const Vec3 elbow(0.5 * std::cos(t1), 0.5 * std::sin(t1), 0);
  const Vec3 wrist = elbow + Vec3(0.3 * std::cos(t1 + t2), 0.3 * std::sin(t1 + t2), 0);
  EXPECT_LE((world[1].translation() - elbow).norm(), 1e-15);
  EXPECT_LE((world[2].translation() - wrist).norm(), 1e-15);
  EXPECT_LE((world[2].linear() - about(Vec3::UnitZ(), t1 + t2).toRotationMatrix()).norm(), 1e-15);
}

TEST(ForwardKinematics, RotationsComposeParentFirst) {
  // Root at (1,2,3) yawed 90°, child 1 m ahead in the root frame, rolled 90°
  // about its X: a grandchild offset +Y in the child frame points world up.
  Skeleton s;
  s.joints = {make_joint("root", -1, {0, 0, 0}), make_joint("child", 0, {1, 0, 0}),
              make_joint("grandchild", 1, {0, 1, 0})};
  Pose pose = rest_pose(s);
  pose.translations[0] = Vec3(1, 2, 3);
  pose.rotations[0] = about(Vec3::UnitZ(), core::kPi / 2);
  pose.rotations[1] = about(Vec3::UnitX(), core::kPi / 2);
  const auto world = forward_kinematics(s, pose);
  EXPECT_LE((world[1].translation() - Vec3(1, 3, 3)).norm(), 1e-15);
  EXPECT_LE((world[2].translation() - Vec3(1, 3, 4)).norm(), 1e-15);
  // The grandchild's X axis is the root's X turned by the yaw: world +Y.
  EXPECT_LE((world[2].linear().col(0) - Vec3::UnitY()).norm(), 1e-15);
}

TEST(ForwardKinematics, AgreesWithJointPositionsOnRandomPoses) {
  const Skeleton s = branching_skeleton();
  core::Rng rng(11);
  std::vector<Transform> world;
  std::vector<Vec3> positions;
  for (int trial = 0; trial < 200; ++trial) {
    Pose pose = rest_pose(s);
    pose.translations[0] = Vec3(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(0, 2));
    pose.translations[2] += Vec3(rng.uniform(-0.1, 0.1), 0, 0);  // an animated non-root translation
    for (Quat& q : pose.rotations) {
      q = about(Vec3(rng.normal(), rng.normal(), rng.normal()), rng.uniform(-core::kPi, core::kPi));
    }
    forward_kinematics(s, pose, world);
    joint_positions(s, pose, positions);
    ASSERT_EQ(positions.size(), world.size());
    for (std::size_t j = 0; j < world.size(); ++j) {
      EXPECT_LE((positions[j] - world[j].translation()).norm(), 1e-12) << "joint " << j;
    }
  }
}

TEST(Skeleton, ValidateAcceptsAGoodSkeleton) { EXPECT_EQ(branching_skeleton().validate(), ""); }

TEST(Skeleton, ValidateNamesEachDefect) {
  EXPECT_EQ(Skeleton{}.validate(), "skeleton has no joints");

  Skeleton unnamed = branching_skeleton();
  unnamed.joints[3].name.clear();
  EXPECT_EQ(unnamed.validate(), "joint 3 has no name");

  Skeleton duplicate = branching_skeleton();
  duplicate.joints[4].name = "a1";
  EXPECT_EQ(duplicate.validate(), "duplicate joint name 'a1'");

  Skeleton child_first = branching_skeleton();
  child_first.joints[2].parent = 3;
  EXPECT_EQ(child_first.validate(), "joint 'a2' is not stored after its parent");

  Skeleton self_parent = branching_skeleton();
  self_parent.joints[2].parent = 2;
  EXPECT_NE(self_parent.validate(), "");

  Skeleton two_roots = branching_skeleton();
  two_roots.joints[4].parent = -1;
  EXPECT_EQ(two_roots.validate(), "joint 'b1' is not stored after its parent");

  Skeleton rooted_root = branching_skeleton();
  rooted_root.joints[0].parent = 1;
  EXPECT_NE(rooted_root.validate(), "");

  Skeleton not_finite = branching_skeleton();
  not_finite.joints[5].offset.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(not_finite.validate(), "joint 'b2' has a non-finite offset");
}

TEST(Clip, ValidateChecksRateFramesAndSizes) {
  Clip clip;
  clip.skeleton = branching_skeleton();
  EXPECT_EQ(clip.validate(), "clip has no frames");
  clip.frames.push_back(rest_pose(clip.skeleton));
  clip.frames.push_back(rest_pose(clip.skeleton));
  EXPECT_EQ(clip.validate(), "");
  EXPECT_DOUBLE_EQ(clip.duration(), 1.0 / 30.0);
  clip.fps = 0.0;
  EXPECT_NE(clip.validate(), "");
  clip.fps = std::numeric_limits<double>::infinity();
  EXPECT_NE(clip.validate(), "");
  clip.fps = 30.0;
  clip.frames[1].rotations.pop_back();
  EXPECT_EQ(clip.validate(), "frame 1 does not have one value per joint");
}

}  // namespace
}  // namespace eugene::mocap
