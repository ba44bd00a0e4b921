#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/geometry.h"
#include "core/rng.h"
#include "mocap/bvh.h"
#include "mocap/roles.h"
#include "mocap/skeleton.h"
#include "tests/support/test_paths.h"

namespace eugene::mocap {
namespace {

using core::Mat3;

// A small human-like skeleton with mirror-image left/right offsets. Built
// facing +X (left along +Y, as Bandai Namco's after conversion) or, with
// `facing_minus_y`, turned so that left lies along +X (as CMU's).
Skeleton symmetric_skeleton(bool facing_minus_y) {
  struct Spec {
    std::string name, parent;
    Vec3 offset;
  };
  std::vector<Spec> specs = {
      {"Hips", "", {0, 0, 0.9}}, {"Spine", "Hips", {0.01, 0, 0.1}}, {"Head", "Spine", {0, 0, 0.5}}};
  for (const auto& [side, sign] : {std::pair{std::string("Left"), 1.0}, {std::string("Right"), -1.0}}) {
    specs.push_back({side + "UpLeg", "Hips", {0, sign * 0.1, -0.05}});
    specs.push_back({side + "Leg", side + "UpLeg", {0.02, sign * 0.01, -0.4}});
    specs.push_back({side + "Foot", side + "Leg", {-0.01, sign * 0.02, -0.42}});
    specs.push_back({side + "Arm", "Spine", {0, sign * 0.18, 0.35}});
    specs.push_back({side + "Hand", side + "Arm", {0.05, sign * 0.5, 0.01}});
  }
  Skeleton skeleton;
  for (const Spec& spec : specs) {
    Joint joint;
    joint.name = spec.name;
    joint.parent = spec.parent.empty() ? -1 : skeleton.find(spec.parent);
    joint.offset = facing_minus_y ? Vec3(spec.offset.y(), -spec.offset.x(), spec.offset.z()) : spec.offset;
    skeleton.joints.push_back(joint);
  }
  return skeleton;
}

Quat random_rotation(core::Rng& rng, double max_angle) {
  const Vec3 axis = Vec3(rng.normal(), rng.normal(), rng.normal()).normalized();
  return Quat(Eigen::AngleAxisd(rng.uniform(-max_angle, max_angle), axis));
}

// Random motion: every joint rotates, the root moves, one knee's translation is
// animated too (as files with position channels on every joint have it).
Clip random_clip(const Skeleton& skeleton, int frames, std::uint64_t seed) {
  core::Rng rng(seed);
  Clip clip;
  clip.name = "random";
  clip.skeleton = skeleton;
  clip.fps = 30.0;
  const int knee = skeleton.find("LeftLeg");
  for (int f = 0; f < frames; ++f) {
    Pose pose = rest_pose(skeleton);
    pose.translations[0] += Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-0.1, 0.1));
    if (knee >= 0) pose.translations[knee] += Vec3(rng.uniform(-0.02, 0.02), 0.01, 0);
    for (Quat& q : pose.rotations) q = random_rotation(rng, 1.5);
    clip.frames.push_back(pose);
  }
  return clip;
}

void expect_same_pose(const Pose& a, const Pose& b, double tolerance) {
  ASSERT_EQ(a.translations.size(), b.translations.size());
  for (std::size_t j = 0; j < a.translations.size(); ++j) {
    EXPECT_LE((a.translations[j] - b.translations[j]).norm(), tolerance) << "joint " << j;
    // q and -q are one rotation; acos-based angles are too coarse near zero.
    const double apart = std::min((a.rotations[j].coeffs() - b.rotations[j].coeffs()).norm(),
                                  (a.rotations[j].coeffs() + b.rotations[j].coeffs()).norm());
    EXPECT_LE(apart, tolerance) << "joint " << j;
  }
}

TEST(Sample, AtFrameTimesIsExactlyThatFrame) {
  const Clip clip = random_clip(symmetric_skeleton(false), 50, 1);
  for (int f = 0; f < clip.frame_count(); ++f) {
    const Pose pose = sample(clip, f / clip.fps);
    for (int j = 0; j < clip.skeleton.size(); ++j) {
      EXPECT_EQ(pose.translations[j], clip.frames[f].translations[j]);
      EXPECT_EQ(pose.rotations[j].coeffs(), clip.frames[f].rotations[j].coeffs());
    }
  }
}

TEST(Sample, HalfwayIsTheMidpointOnTheShorterArc) {
  Clip clip = random_clip(symmetric_skeleton(false), 2, 2);
  // The second frame's quaternions with flipped signs: same rotations, and
  // slerp must still take the short way.
  for (Quat& q : clip.frames[1].rotations) q.coeffs() = -q.coeffs();
  const Pose mid = sample(clip, 0.5 / clip.fps);
  for (int j = 0; j < clip.skeleton.size(); ++j) {
    const Vec3 expected = 0.5 * (clip.frames[0].translations[j] + clip.frames[1].translations[j]);
    EXPECT_LE((mid.translations[j] - expected).norm(), 1e-12);
    const double whole =
        core::rotation_angle_between(clip.frames[0].rotations[j], clip.frames[1].rotations[j]);
    EXPECT_NEAR(core::rotation_angle_between(clip.frames[0].rotations[j], mid.rotations[j]), whole / 2, 1e-9);
    EXPECT_NEAR(core::rotation_angle_between(mid.rotations[j], clip.frames[1].rotations[j]), whole / 2, 1e-9);
  }
}

TEST(Sample, ClampsToTheClip) {
  const Clip clip = random_clip(symmetric_skeleton(false), 5, 3);
  expect_same_pose(sample(clip, -1.0), clip.frames.front(), 0.0);
  expect_same_pose(sample(clip, 10.0), clip.frames.back(), 0.0);
  expect_same_pose(sample(clip, std::nan("")), clip.frames.front(), 0.0);
}

TEST(Resample, SameRateIsIdentity) {
  const Clip clip = random_clip(symmetric_skeleton(false), 40, 4);
  const Clip same = resample(clip, clip.fps);
  ASSERT_EQ(same.frame_count(), clip.frame_count());
  for (int f = 0; f < clip.frame_count(); ++f) expect_same_pose(same.frames[f], clip.frames[f], 0.0);
}

TEST(Resample, UpAndBackDownReproducesThePoses) {
  const Clip clip = random_clip(symmetric_skeleton(false), 31, 5);
  const Clip fine = resample(clip, 120.0);
  EXPECT_EQ(fine.frame_count(), 121);
  EXPECT_DOUBLE_EQ(fine.duration(), clip.duration());
  const Clip back = resample(fine, 30.0);
  ASSERT_EQ(back.frame_count(), clip.frame_count());
  for (int f = 0; f < clip.frame_count(); ++f) expect_same_pose(back.frames[f], clip.frames[f], 1e-12);
}

TEST(Resample, KeepsTheDurationAtRatesThatDoNotDivideIt) {
  const Clip clip = random_clip(symmetric_skeleton(false), 31, 6);  // 1 s
  const Clip film = resample(clip, 24.0);
  EXPECT_EQ(film.frame_count(), 25);
  EXPECT_DOUBLE_EQ(film.duration(), 1.0);
  const Clip odd = resample(clip, 7.5);  // frames at 0, 1/7.5, ..., 7/7.5 s
  EXPECT_EQ(odd.frame_count(), 8);
  expect_same_pose(odd.frames[3], sample(clip, 3 / 7.5), 0.0);
}

TEST(MirrorPairs, PairsEveryScheme) {
  Skeleton skeleton;
  for (const char* name : {"Hips", "LHipJoint", "RHipJoint", "LeftUpLeg", "RightUpLeg", "Shoulder_L",
                           "Shoulder_R", "hand.l", "hand.r", "Spine", "LeftOnly"}) {
    Joint joint;
    joint.name = name;
    joint.parent = skeleton.joints.empty() ? -1 : 0;
    skeleton.joints.push_back(joint);
  }
  const std::vector<int> pair = mirror_pairs(skeleton);
  const std::vector<int> expected = {0, 2, 1, 4, 3, 6, 5, 8, 7, 9, 10};
  EXPECT_EQ(pair, expected);
}

// Heading [rad] of the body from its hips: left is the heading plus 90 degrees.
double hip_heading(const Skeleton& skeleton, const Pose& pose) {
  std::vector<Vec3> p;
  joint_positions(skeleton, pose, p);
  const Vec3 left = p[skeleton.find("LeftUpLeg")] - p[skeleton.find("RightUpLeg")];
  return std::atan2(-left.x(), left.y());
}

class MirrorBothFacings : public ::testing::TestWithParam<bool> {};

TEST_P(MirrorBothFacings, TwiceIsTheOriginal) {
  const Clip clip = random_clip(symmetric_skeleton(GetParam()), 20, 7);
  const Clip twice = mirror(mirror(clip));
  ASSERT_EQ(twice.frame_count(), clip.frame_count());
  for (int f = 0; f < clip.frame_count(); ++f) expect_same_pose(twice.frames[f], clip.frames[f], 1e-12);
}

TEST_P(MirrorBothFacings, WorldIsTheReflectionWithSidesSwapped) {
  const Skeleton skeleton = symmetric_skeleton(GetParam());
  const Clip clip = random_clip(skeleton, 20, 8);
  const Clip mirrored = mirror(clip);
  const std::vector<int> pair = mirror_pairs(skeleton);
  const Mat3 s = Vec3(1, -1, 1).asDiagonal();
  // The skeleton's symmetry: y -> -y when it faces X, x -> -x when it faces -Y.
  const Mat3 m = GetParam() ? Mat3(Vec3(-1, 1, 1).asDiagonal()) : s;
  for (int f = 0; f < clip.frame_count(); ++f) {
    const auto world = forward_kinematics(skeleton, clip.frames[f]);
    const auto world_mirrored = forward_kinematics(skeleton, mirrored.frames[f]);
    for (int j = 0; j < skeleton.size(); ++j) {
      const Transform& original = world[pair[j]];
      EXPECT_LE((world_mirrored[j].translation() - s * original.translation()).norm(), 1e-12);
      EXPECT_LE((world_mirrored[j].linear() - s * original.linear() * m).norm(), 1e-12);
    }
  }
}

TEST_P(MirrorBothFacings, LeftTurnBecomesRightTurn) {
  const Skeleton skeleton = symmetric_skeleton(GetParam());
  Clip clip;
  clip.skeleton = skeleton;
  for (int f = 0; f < 30; ++f) {
    Pose pose = rest_pose(skeleton);
    const double yaw = 0.05 * f;
    pose.translations[0] = Vec3(std::cos(yaw), std::sin(yaw), 0.9);
    pose.rotations[0] = Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ())) *
                        Quat(Eigen::AngleAxisd(0.02 * std::sin(f), Vec3(1, 2, 3).normalized()));
    clip.frames.push_back(pose);
  }
  const Clip mirrored = mirror(clip);
  for (int f = 1; f < clip.frame_count(); ++f) {
    const double turn =
        core::wrap_angle(hip_heading(skeleton, clip.frames[f]) - hip_heading(skeleton, clip.frames[f - 1]));
    const double mirrored_turn = core::wrap_angle(hip_heading(skeleton, mirrored.frames[f]) -
                                                  hip_heading(skeleton, mirrored.frames[f - 1]));
    EXPECT_GT(turn, 0.0);
    EXPECT_NEAR(mirrored_turn, -turn, 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Facings, MirrorBothFacings, ::testing::Bool(), [](const auto& param_info) {
  return std::string(param_info.param ? "FacingMinusY" : "FacingX");
});

// Total heading change [rad] of a clip, from the hip joints the roles name.
double total_turn(const Clip& clip) {
  const auto roles = find_roles(clip.skeleton);
  EXPECT_TRUE(roles.has_value());
  double turn = 0.0, previous = 0.0;
  std::vector<Vec3> p;
  for (int f = 0; f < clip.frame_count(); ++f) {
    joint_positions(clip.skeleton, clip.frames[f], p);
    const Vec3 left = p[roles->left_leg.hip] - p[roles->right_leg.hip];
    const double heading = std::atan2(-left.x(), left.y());
    if (f > 0) turn += core::wrap_angle(heading - previous);
    previous = heading;
  }
  return turn;
}

TEST(Mirror, CapturedLeftTurnTurnsRight) {
  EUGENE_REQUIRE_SHARED();
  for (const char* name : {"dataset-2_walk-turn-left_active_001.bvh", "35_07.bvh"}) {
    SCOPED_TRACE(name);
    const auto dir = std::string(name).starts_with("dataset") ? "mocap/bandai-namco-2" : "mocap/cmu";
    auto bvh = read_bvh(eugene::testing::shared_dir() / dir / name);
    ASSERT_TRUE(bvh.has_value()) << bvh.error().what();
    const Clip& clip = bvh->clip;
    const Clip mirrored = mirror(clip);
    const double turn = total_turn(clip);
    EXPECT_NEAR(total_turn(mirrored), -turn, 1e-6);
    if (clip.name.starts_with("dataset-2_walk-turn-left")) {
      EXPECT_GT(turn, core::deg_to_rad(45.0));
    }
    // Joints the file does not translate keep their rest offsets: the
    // mirrored poses fit the unchanged skeleton.
    const std::vector<int> pair = mirror_pairs(clip.skeleton);
    auto still = [&](int j) {
      return std::ranges::all_of(clip.frames, [&](const Pose& pose) {
        return (pose.translations[j] - clip.skeleton.joints[j].offset).norm() <= 1e-6;
      });
    };
    int kept = 0;
    for (int j = 1; j < clip.skeleton.size(); ++j) {
      if (!still(j) || !still(pair[j])) continue;
      ++kept;
      for (const Pose& pose : mirrored.frames)
        EXPECT_EQ(pose.translations[j], clip.skeleton.joints[j].offset);
    }
    EXPECT_GE(kept, clip.skeleton.size() / 2);
    // Positions are the reflected originals up to the skeleton's own asymmetry.
    std::vector<Vec3> p, q;
    double worst = 0.0;
    for (int f = 0; f < clip.frame_count(); ++f) {
      joint_positions(clip.skeleton, clip.frames[f], p);
      joint_positions(clip.skeleton, mirrored.frames[f], q);
      for (int j = 0; j < clip.skeleton.size(); ++j) {
        worst = std::max(worst, (q[j] - Vec3(p[pair[j]].x(), -p[pair[j]].y(), p[pair[j]].z())).norm());
      }
    }
    // Bandai Namco's skeleton is symmetric to a fraction of a millimetre, CMU's
    // captured bones differ by up to a few centimetres between sides.
    EXPECT_LT(worst, clip.name.starts_with("dataset") ? 0.002 : 0.05) << "metres";
    // Below the pelvis (whose rotation carries the heading, which mirroring
    // changes), mirrored local rotations stay near the originals on average (a
    // wrong half turn about a bone would put them near 180°), so mirrored and
    // original cycles can be blended.
    const auto roles = find_roles(clip.skeleton);
    ASSERT_TRUE(roles.has_value());
    for (int j = roles->pelvis + 1; j < clip.skeleton.size(); ++j) {
      double sum = 0.0;
      for (int f = 0; f < clip.frame_count(); ++f) {
        sum += core::rotation_angle_between(clip.frames[f].rotations[j], mirrored.frames[f].rotations[j]);
      }
      EXPECT_LT(sum / clip.frame_count(), core::deg_to_rad(90.0)) << clip.skeleton.joints[j].name;
    }
  }
}

}  // namespace
}  // namespace eugene::mocap
