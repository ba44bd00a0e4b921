#include "pipeline/object_hold.h"

#include <gtest/gtest.h>

#include <cmath>

namespace eugene::pipeline {
namespace {

core::Transform pose(double x, double y, double z, double yaw) {
  core::Transform t = core::Transform::Identity();
  t.linear() = Eigen::AngleAxisd(yaw, core::Vec3::UnitZ()).toRotationMatrix();
  t.translation() = core::Vec3(x, y, z);
  return t;
}

// A carrier walking along +Y (heading 90°) with the object 0.4 m ahead at
// 1.0 m: frames 0–2 at rest, 3–4 raised 0.2 m, 5 turned 15°, 6 back at rest
// 0.05 m to the side (within the rest hold).
TEST(ObjectHold, FindsTheRunsOffTheRestHoldInTheCarriersFrame) {
  scenes::Scene scene;
  scenes::Actor carrier;
  carrier.start = {1.0, 2.0, core::kPi / 2};
  scene.actors.push_back(carrier);
  scene.object.start = pose(1.0, 2.4, 1.0, core::kPi / 2);

  Animation animation;
  planning::TimedPath timed;
  timed.actors.resize(1);
  const double turn = core::deg_to_rad(15.0);
  for (int f = 0; f < 7; ++f) {
    const double y = 2.0 + 0.1 * f;  // the carrier walks on
    locomotion::TrajectorySample sample;
    sample.position = core::Vec2(1.0, y);
    sample.heading = core::kPi / 2;
    timed.actors[0].samples.push_back(sample);
    const double z = f == 3 || f == 4 ? 1.2 : 1.0;
    const double yaw = core::kPi / 2 + (f == 5 ? turn : 0.0);
    const double side = f == 6 ? -0.05 : 0.0;  // to the carrier's left is -X here
    animation.object.push_back(pose(1.0 + side, y + 0.4, z, yaw));
  }
  const ObjectHold hold = object_hold(animation, timed, scene, 0);
  EXPECT_EQ(hold.frames_off_rest, 3);
  ASSERT_EQ(hold.runs_off_rest.size(), 1u);
  EXPECT_EQ(hold.runs_off_rest[0][0], 3);
  EXPECT_EQ(hold.runs_off_rest[0][1], 5);
  EXPECT_NEAR(hold.max_rise_m, 0.2, 1e-12);
  EXPECT_NEAR(hold.max_drop_m, 0.0, 1e-12);
  EXPECT_NEAR(hold.max_turn_deg, 15.0, 1e-9);
  EXPECT_NEAR(hold.max_shift_m, 0.05, 1e-12);
}

}  // namespace
}  // namespace eugene::pipeline
