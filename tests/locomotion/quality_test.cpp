#include "locomotion/quality.h"

#include <cmath>

#include <gtest/gtest.h>

namespace eugene::locomotion {
namespace {

// Pelvis with two legs of hip -> ankle -> toe, facing +X, left = +Y.
struct Legs {
  mocap::Clip clip;
  mocap::JointRoles roles;
};

Legs make_legs(int frames, double fps) {
  Legs legs;
  mocap::Skeleton& s = legs.clip.skeleton;
  s.joints = {
      {"pelvis", -1, core::Vec3(0, 0, 0.9), {}, {}},   {"hip_l", 0, core::Vec3(0, 0.1, 0), {}, {}},
      {"ankle_l", 1, core::Vec3(0, 0, -0.8), {}, {}},  {"toe_l", 2, core::Vec3(0.15, 0, -0.08), {}, {}},
      {"hip_r", 0, core::Vec3(0, -0.1, 0), {}, {}},    {"ankle_r", 4, core::Vec3(0, 0, -0.8), {}, {}},
      {"toe_r", 5, core::Vec3(0.15, 0, -0.08), {}, {}}};
  legs.roles.pelvis = 0;
  legs.roles.left_leg = {1, -1, 2, 3};
  legs.roles.right_leg = {4, -1, 5, 6};
  legs.clip.fps = fps;
  legs.clip.frames.assign(static_cast<std::size_t>(frames), rest_pose(s));
  return legs;
}

TEST(Quality, FootSkateMeasuresTheSlideOfPlantedJointsAtThirtyFps) {
  // The whole body slides 2 mm a frame at 60 fps: 4 mm a frame at 30 fps.
  Legs legs = make_legs(11, 60.0);
  for (int f = 0; f < 11; ++f) legs.clip.frames[f].translations[0].x() = 0.002 * f;
  const ContactFlags planted(11, 1);
  const FootSkate skate = foot_skate(legs.clip, legs.roles, planted, planted);
  EXPECT_NEAR(skate.mean_mm, 4.0, 1e-9);
  EXPECT_NEAR(skate.max_mm, 4.0, 1e-9);
  EXPECT_EQ(skate.contact_frames, 4 * 10);

  JointContacts heels_only{planted, ContactFlags(11, 0), planted, ContactFlags(11, 0)};
  EXPECT_EQ(foot_skate(legs.clip, legs.roles, heels_only).contact_frames, 2 * 10);
}

TEST(Quality, FeetThatDoNotMoveHaveNoSkate) {
  const Legs legs = make_legs(30, 30.0);
  const FootSkate skate = foot_skate(legs.clip, legs.roles);
  EXPECT_GT(skate.contact_frames, 0);
  EXPECT_EQ(skate.max_mm, 0.0);
}

TEST(Quality, ContactHeightComparesEachPlantedJointWithItsReference) {
  Legs legs = make_legs(5, 30.0);
  legs.clip.frames[2].translations[0].z() += 0.01;  // the body lifts 1 cm on frame 2
  const ContactFlags planted(5, 1);
  const JointContacts all{planted, planted, planted, planted};
  const ContactHeight height = contact_height(legs.clip, legs.roles, all, 0.1, 0.02);
  EXPECT_NEAR(height.max_abs_error_m, 0.01, 1e-12);
  EXPECT_NEAR(height.mean_error_m, 0.01 / 5, 1e-12);
}

TEST(Quality, PathErrorIsTheRootsDistanceFromTheTrajectory) {
  Legs legs = make_legs(31, 30.0);
  Trajectory trajectory;
  trajectory.fps = 30.0;
  for (int f = 0; f < 31; ++f) {
    legs.clip.frames[f].translations[0] = core::Vec3(0.04 * f, 0.03, 0.9);  // 3 cm to the left
    trajectory.samples.push_back({core::Vec2(0.04 * f, 0.0), 0.0, 1.2, 0.0});
  }
  const PathError error = path_error(legs.clip, legs.roles, trajectory);
  EXPECT_NEAR(error.rms_cm, 3.0, 1e-9);
  EXPECT_NEAR(error.max_cm, 3.0, 1e-9);
  EXPECT_NEAR(error.max_heading_deg, 0.0, 1e-9);

  // A body turned 5 degrees away from the planned heading.
  for (auto& pose : legs.clip.frames)
    pose.rotations[0] = core::Quat(Eigen::AngleAxisd(core::deg_to_rad(5), core::Vec3::UnitZ()));
  EXPECT_NEAR(path_error(legs.clip, legs.roles, trajectory).max_heading_deg, 5.0, 1e-9);
}

TEST(Quality, ContinuityFindsTheLargestJointStep) {
  Legs legs = make_legs(6, 30.0);
  legs.clip.frames[4].rotations[2] = core::Quat(Eigen::AngleAxisd(0.3, core::Vec3::UnitY()));
  legs.clip.frames[5].rotations[2] = legs.clip.frames[4].rotations[2];
  const Continuity jumps = continuity(legs.clip);
  EXPECT_NEAR(jumps.max_joint_step_rad, 0.3, 1e-12);
  EXPECT_NEAR(jumps.max_angular_speed, 9.0, 1e-9);
  EXPECT_EQ(jumps.worst_joint, 2);
  EXPECT_EQ(jumps.worst_frame, 4);
}

}  // namespace
}  // namespace eugene::locomotion
