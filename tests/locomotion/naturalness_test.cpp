#include "locomotion/naturalness.h"

#include <cmath>

#include <gtest/gtest.h>

namespace eugene::locomotion {
namespace {

// Pelvis with two legs of hip -> knee -> ankle -> toe, facing +X, left = +Y,
// standing straight: hip 0.9 m, knee 0.5 m, ankle 0.1 m above the floor.
struct Legs {
  mocap::Clip clip;
  mocap::JointRoles roles;
};

Legs make_legs(int frames, double fps = 30.0) {
  Legs legs;
  mocap::Skeleton& s = legs.clip.skeleton;
  s.joints = {
      {"pelvis", -1, core::Vec3(0, 0, 0.9), {}, {}},    {"hip_l", 0, core::Vec3(0, 0.1, 0), {}, {}},
      {"knee_l", 1, core::Vec3(0, 0, -0.4), {}, {}},    {"ankle_l", 2, core::Vec3(0, 0, -0.4), {}, {}},
      {"toe_l", 3, core::Vec3(0.15, 0, -0.08), {}, {}}, {"hip_r", 0, core::Vec3(0, -0.1, 0), {}, {}},
      {"knee_r", 5, core::Vec3(0, 0, -0.4), {}, {}},    {"ankle_r", 6, core::Vec3(0, 0, -0.4), {}, {}},
      {"toe_r", 7, core::Vec3(0.15, 0, -0.08), {}, {}}};
  legs.roles.pelvis = 0;
  legs.roles.left_leg = {1, 2, 3, 4};
  legs.roles.right_leg = {5, 6, 7, 8};
  legs.clip.fps = fps;
  legs.clip.frames.assign(static_cast<std::size_t>(frames), rest_pose(s));
  return legs;
}

Trajectory at_speed(int frames, double v) {
  Trajectory trajectory;
  trajectory.samples.resize(static_cast<std::size_t>(frames));
  for (TrajectorySample& s : trajectory.samples) s.v = v;
  return trajectory;
}

std::vector<core::Vec3> positions(const mocap::Clip& clip, int frame) {
  std::vector<core::Transform> world;
  mocap::forward_kinematics(clip.skeleton, clip.frames[frame], world);
  std::vector<core::Vec3> p;
  for (const core::Transform& t : world) p.push_back(t.translation());
  return p;
}

TEST(Naturalness, KneeFlexionIsTheAngleBetweenThighAndShank) {
  Legs legs = make_legs(1);
  EXPECT_NEAR(knee_flexion(positions(legs.clip, 0), legs.roles.left_leg), 0.0, 1e-12);
  // The left knee bent by 30° about the lateral axis.
  legs.clip.frames[0].rotations[2] =
      core::Quat(Eigen::AngleAxisd(core::deg_to_rad(30.0), core::Vec3::UnitY()));
  EXPECT_NEAR(knee_flexion(positions(legs.clip, 0), legs.roles.left_leg), core::deg_to_rad(30.0), 1e-12);
  EXPECT_NEAR(knee_flexion(positions(legs.clip, 0), legs.roles.right_leg), 0.0, 1e-12);
}

TEST(Naturalness, GaitShapeMeasuresStanceKneesAndPelvisWhileWalkingOnly) {
  Legs legs = make_legs(20);
  // Planted feet throughout; knees bent 20° on the walking frames, 60° on
  // the standing ones, which the shape must not see.
  for (int f = 0; f < 20; ++f) {
    const double bend = core::deg_to_rad(f < 10 ? 20.0 : 60.0);
    legs.clip.frames[f].rotations[2] = core::Quat(Eigen::AngleAxisd(bend, core::Vec3::UnitY()));
    legs.clip.frames[f].rotations[6] = core::Quat(Eigen::AngleAxisd(bend, core::Vec3::UnitY()));
  }
  Trajectory trajectory = at_speed(20, 1.0);
  for (int f = 10; f < 20; ++f) trajectory.samples[f].v = 0.0;
  const GaitShape shape = gait_shape(legs.clip, legs.roles, trajectory);
  EXPECT_EQ(shape.frames, 10);
  EXPECT_NEAR(shape.min_stance_knee_deg, 20.0, 1e-9);
  EXPECT_NEAR(shape.median_pelvis_height_m, 0.9, 1e-12);
  EXPECT_NEAR(median_walking_speed(trajectory), 1.0, 1e-12);
}

TEST(Naturalness, FloorSlideSeesFeetSlidingFastAtFloorHeight) {
  // The skate figure's contacts need a slow foot; a skid at 5 cm a frame
  // along the floor is a slide all the same.
  Legs legs = make_legs(30);
  for (int f = 0; f < 30; ++f) legs.clip.frames[f].translations[0].x() = f < 10 ? 0.05 * f : 0.45;
  const FloorSlide slide = floor_slide(legs.clip, legs.roles);
  EXPECT_EQ(slide.runs, 4);  // each ankle and toe stays on the floor: one run each
  EXPECT_EQ(slide.runs_over_limit, 4);
  EXPECT_NEAR(slide.worst_cm, 45.0, 1e-9);

  const FloorSlide still = floor_slide(make_legs(30).clip, legs.roles);
  EXPECT_EQ(still.runs_over_limit, 0);
  EXPECT_EQ(still.worst_cm, 0.0);
}

TEST(Naturalness, RestPosesFindAHeelUpWhileStanding) {
  Legs legs = make_legs(10);
  Trajectory trajectory = at_speed(10, 0.0);
  RestPoses rest = rest_poses(legs.clip, legs.roles, trajectory);
  EXPECT_EQ(rest.frames, 10);
  EXPECT_EQ(rest.frames_not_flat, 0);
  EXPECT_NEAR(rest.min_feet_apart_m, 0.2, 1e-12);
  EXPECT_NEAR(rest.max_feet_apart_m, 0.2, 1e-12);
  // Frame 9 stands on the left toe, the heel 8 cm up: frozen mid-stride.
  legs.clip.frames[9].rotations[3] = core::Quat(Eigen::AngleAxisd(-0.5, core::Vec3::UnitY()));
  legs.clip.frames[9].translations[3].z() += 0.08;
  rest = rest_poses(legs.clip, legs.roles, trajectory);
  EXPECT_EQ(rest.frames_not_flat, 1);
  EXPECT_GT(rest.worst_lift_m, 0.07);
}

}  // namespace
}  // namespace eugene::locomotion
