#include "locomotion/path_spec.h"

#include <cmath>

#include <gtest/gtest.h>

namespace eugene::locomotion {
namespace {

Trajectory parse(const std::string& text, double fps = 30.0) {
  auto trajectory = parse_path_spec(text, "test.path", fps);
  EXPECT_TRUE(trajectory) << trajectory.error().what();
  return trajectory ? *trajectory : Trajectory{};
}

std::string error_of(const std::string& text) {
  auto trajectory = parse_path_spec(text, "test.path", 30.0);
  EXPECT_FALSE(trajectory);
  return trajectory ? std::string() : trajectory.error().what();
}

TEST(PathSpec, StraightAtSpeedKeepsSpeedAndEndsAtItsLength) {
  const Trajectory t = parse("speed 1.2\nstraight 6\n");
  ASSERT_GT(t.frame_count(), 100);
  for (const auto& sample : t.samples) {
    EXPECT_NEAR(sample.v, 1.2, 1e-9);
    EXPECT_NEAR(sample.omega, 0.0, 1e-12);
    EXPECT_NEAR(sample.position.y(), 0.0, 1e-9);
  }
  EXPECT_NEAR(t.samples.back().position.x(), 6.0, 1e-6);
  EXPECT_NEAR(t.duration(), 5.0, 1.0 / 30.0 + 1e-9);
}

TEST(PathSpec, ArcEndsOnItsCircleWithOmegaEqualToSpeedOverRadius) {
  const Trajectory t = parse("speed 1.0\narc 1.5 90\n");
  const auto& end = t.samples.back();
  EXPECT_NEAR(end.position.x(), 1.5, 2e-4);
  EXPECT_NEAR(end.position.y(), 1.5, 2e-4);
  EXPECT_NEAR(end.heading, core::kPi / 2, 1e-4);
  for (std::size_t i = 1; i + 1 < t.samples.size(); ++i) EXPECT_NEAR(t.samples[i].omega, 1.0 / 1.5, 1e-6);
}

TEST(PathSpec, RightArcTurnsNegative) {
  const Trajectory t = parse("speed 1.0\narc 4 -60\n");
  EXPECT_LT(t.samples[t.frame_count() / 2].omega, 0.0);
  EXPECT_NEAR(t.samples.back().heading, -core::kPi / 3, 1e-4);
}

TEST(PathSpec, SCurveShiftsSidewaysAndEndsWithTheStartHeading) {
  const Trajectory t = parse("speed 1.0\nstraight 1\nscurve 6 1.5\nstraight 1\n");
  const auto& end = t.samples.back();
  EXPECT_NEAR(end.position.y(), 1.5, 1e-3);
  EXPECT_NEAR(end.heading, 0.0, 1e-6);
  double max_omega = 0.0;
  for (const auto& s : t.samples) max_omega = std::max(max_omega, std::abs(s.omega));
  EXPECT_GT(max_omega, 0.1);
}

TEST(PathSpec, FromRestToRestRespectsTheAccelerationLimitAndStops) {
  const Trajectory t = parse("accel 0.5\nspeed 1.0\nfrom_rest\nto_rest\nstraight 5\n");
  EXPECT_EQ(t.samples.front().v, 0.0);
  EXPECT_EQ(t.samples.back().v, 0.0);
  EXPECT_NEAR(t.samples.back().position.x(), 5.0, 1e-9);
  double top = 0.0;
  // The stop falls between two frames, so the last frame is left out.
  for (int i = 1; i + 1 < t.frame_count(); ++i) {
    const double dv = std::abs(t.samples[i].v - t.samples[i - 1].v) * t.fps;
    EXPECT_LE(dv, 0.5 + 0.05) << "frame " << i;
    top = std::max(top, t.samples[i].v);
  }
  EXPECT_NEAR(top, 1.0, 1e-9);
  EXPECT_LT(t.samples[t.frame_count() - 2].v, 0.1);
}

TEST(PathSpec, HoldsAddStandingFramesAtBothEnds) {
  const Trajectory t = parse("hold 1\nspeed 1\nstraight 2\nhold 0.5\n");
  for (int i = 0; i < 30; ++i) EXPECT_EQ(t.samples[i].v, 0.0);
  for (int i = 1; i <= 15; ++i) EXPECT_EQ(t.samples[t.frame_count() - i].v, 0.0);
}

TEST(PathSpec, WaypointsAreReachedWithRoundedCorners) {
  const Trajectory t = parse("speed 1\ncorner 1\nwaypoint 4 0\nwaypoint 4 4\n");
  EXPECT_NEAR(t.samples.back().position.x(), 4.0, 1e-3);
  EXPECT_NEAR(t.samples.back().position.y(), 4.0, 1e-3);
  for (const auto& s : t.samples) EXPECT_LE(std::abs(s.omega), 1.0 + 1e-6);
}

TEST(PathSpec, CommentsBlankLinesAndCrlfAreAccepted) {
  const Trajectory t = parse("# a path\r\n\r\nspeed 1.0   # cruise\r\nstraight 2\r\n");
  EXPECT_NEAR(t.samples.back().position.x(), 2.0, 1e-9);
}

TEST(PathSpec, BadInputNamesFileLineAndReason) {
  EXPECT_EQ(error_of("speed 1\nwobble 3\n").rfind("test.path:2: unknown command 'wobble'", 0), 0u);
  EXPECT_EQ(error_of("speed abc\n"), "test.path:1: 'abc' is not a number");
  EXPECT_EQ(error_of("straight 1 2\n"), "test.path:1: straight takes 1 number(s), got 2");
  EXPECT_EQ(error_of("arc -1 90\n"), "test.path:1: arc: radius must be positive");
  EXPECT_EQ(error_of("speed nan\n"), "test.path:1: 'nan' is not finite");
  EXPECT_EQ(error_of("speed 1\n"), "test.path: the path has no segments");
  EXPECT_EQ(error_of("corner 2\nwaypoint 0.5 0.5\n").rfind("test.path:2: waypoint lies inside", 0), 0u);
  EXPECT_EQ(error_of("straight 1\nhold 1\nstraight 1\n"),
            "test.path:3: a hold may only come before all motion or after it");
}

}  // namespace
}  // namespace eugene::locomotion
