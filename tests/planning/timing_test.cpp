#include "planning/timing.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/planning/planning_scenes.h"

namespace eugene::planning {
namespace {

// A path of one local path from `from` to `to` for the scene's only actor.
PlannedPath single_piece(const scenes::Scene& scene, Pose2 from, Pose2 to) {
  Configuration a, b;
  a.actors = {from};
  b.actors = {to};
  a.object_position = scene.object.start.translation();
  b.object_position = a.object_position + core::Vec3(to.x - from.x, to.y - from.y, 0.0);
  PlannedPath path;
  path.waypoints = {a, b};
  path.pieces.push_back(*LocalPath::steer(a, b, PathSettings{}, 0.25));
  return path;
}

// Properties every timed path must have: exact ends at rest, limits held,
// and per-frame speeds that agree with how far the frames move.
void expect_within_limits(const scenes::Scene& scene, const PlannedPath& path, const TimedPath& timed) {
  ASSERT_GE(timed.frames.size(), 2u);
  for (std::size_t a = 0; a < scene.actors.size(); ++a) {
    const scenes::ActorLimits& lim = scene.actors[a].limits;
    const auto& samples = timed.actors[a].samples;
    ASSERT_EQ(samples.size(), timed.frames.size());
    EXPECT_NEAR(samples.front().position.x(), path.waypoints.front().actors[a].x, 1e-12);
    EXPECT_NEAR(samples.back().position.x(), path.waypoints.back().actors[a].x, 1e-12);
    EXPECT_NEAR(samples.back().position.y(), path.waypoints.back().actors[a].y, 1e-12);
    EXPECT_EQ(samples.front().v, 0.0);
    EXPECT_EQ(samples.back().v, 0.0);
    const ActorMotionFigures& f = timed.figures[a];
    EXPECT_LE(f.max_speed, lim.max_speed + 1e-9);
    EXPECT_LE(f.max_turn_rate, lim.max_turn_rate + 1e-9);
    // Finite differences of sampled speeds: a few percent of discretization slack.
    EXPECT_LE(f.max_acceleration, lim.max_acceleration * 1.05);
    EXPECT_LE(f.max_turn_acceleration, lim.max_turn_acceleration * 1.05);
    const double blend = TimingSettings{}.junction_blend, frame = 1.0 / timed.fps;
    EXPECT_LE(f.max_speed_jump, lim.max_acceleration * (blend + frame) * 1.05);
    EXPECT_LE(f.max_turn_rate_jump, lim.max_turn_acceleration * (blend + frame) * 1.05);
    double walked = 0.0, integrated = 0.0;
    for (std::size_t n = 1; n < samples.size(); ++n) {
      walked += (samples[n].position - samples[n - 1].position).norm();
      integrated += 0.5 * (samples[n].v + samples[n - 1].v) / timed.fps;
    }
    EXPECT_NEAR(integrated, walked, 0.01 * walked + 1e-3) << "actor " << a;
  }
  EXPECT_TRUE((timed.frames.back().object_position - path.waypoints.back().object_position).norm() < 1e-12);
}

TEST(Timing, StraightWalkIsTheTrapezoidOfTheLimits) {
  const auto scene = testing::load_test_scene(testing::narrow_doors_yaml(1), "timing_straight");
  const PlannedPath path = single_piece(scene, {-5, 0, 0}, {0, 0, 0});
  TimingSettings settings;
  auto timed = time_path(path, scene, settings);
  ASSERT_TRUE(timed) << timed.error().what();
  expect_within_limits(scene, path, *timed);
  const scenes::ActorLimits& lim = scene.actors[0].limits;
  // Accelerate to v_max, cruise, brake: T = L / v_max + v_max / a.
  const double expected = 5.0 / lim.max_speed + lim.max_speed / lim.max_acceleration;
  EXPECT_NEAR(timed->duration(), expected, 1.0 / settings.fps + 0.01);
  EXPECT_NEAR(timed->figures[0].max_speed, lim.max_speed, 0.01);
  for (const auto& sample : timed->actors[0].samples) EXPECT_NEAR(sample.omega, 0.0, 1e-9);
}

TEST(Timing, AnEndHoldAddsStillFramesAtTheGoal) {
  const auto scene = testing::load_test_scene(testing::narrow_doors_yaml(1), "timing_hold");
  const PlannedPath path = single_piece(scene, {-5, 0, 0}, {0, 0, 0});
  auto moving = time_path(path, scene, TimingSettings{});
  ASSERT_TRUE(moving) << moving.error().what();
  TimingSettings settings;
  settings.end_hold = 1.0;
  auto held = time_path(path, scene, settings);
  ASSERT_TRUE(held) << held.error().what();
  expect_within_limits(scene, path, *held);
  const std::size_t frames = moving->frames.size();
  ASSERT_EQ(held->frames.size(), frames + 30);
  // The motion itself is unchanged; after it every frame is the goal, still.
  for (std::size_t n = 0; n < held->frames.size(); ++n) {
    const locomotion::TrajectorySample& s = held->actors[0].samples[n];
    const locomotion::TrajectorySample& reference = moving->actors[0].samples[std::min(n, frames - 1)];
    EXPECT_EQ(s.position, reference.position) << "frame " << n;
    EXPECT_EQ(s.heading, reference.heading) << "frame " << n;
    if (n >= frames - 1) {
      EXPECT_EQ(s.v, 0.0);
      EXPECT_EQ(s.omega, 0.0);
      EXPECT_EQ(held->frames[n].object_position, path.waypoints.back().object_position);
    }
  }
  settings.end_hold = -1.0;
  EXPECT_FALSE(time_path(path, scene, settings));
  settings.end_hold = std::nan("");
  EXPECT_FALSE(time_path(path, scene, settings));
}

TEST(Timing, ATurnSlowsToTheTurnRateAndTheHullsSpeed) {
  const auto scene = testing::load_test_scene(testing::narrow_doors_yaml(1), "timing_turn");
  const PlannedPath path = single_piece(scene, {0, 0, 0}, {2, 2, core::kPi / 2});
  // A hull that allows at most 0.6 m/s when turning at all.
  TimingSettings settings;
  settings.hulls.push_back(locomotion::VelocityHull({{0.0, 0.0}, {0.6, -1.0}, {1.4, 0.0}, {0.6, 1.0}}, 1.0));
  auto timed = time_path(path, scene, settings);
  ASSERT_TRUE(timed) << timed.error().what();
  expect_within_limits(scene, path, *timed);
  for (const auto& sample : timed->actors[0].samples) {
    const auto range =
        settings.hulls[0]->speed_range_for_curvature(sample.v > 0 ? sample.omega / sample.v : 0);
    ASSERT_TRUE(range);
    EXPECT_LE(sample.v, range->hi + 1e-6);
  }
  EXPECT_EQ(timed->figures[0].outside_hull_frames, 0);
}

// Plans the scene's query, times the path and checks every timed frame: the
// limits, the link and no collision at every frame.
void expect_timed_plan_valid(const scenes::Scene& scene) {
  PlannerSettings planner_settings;
  planner_settings.learn_until_connected = true;
  auto planner = Planner::make(scene, default_reach(scene), planner_settings);
  ASSERT_TRUE(planner);
  auto outcome = planner->plan(scene.seed);
  ASSERT_TRUE(outcome && outcome->found);
  auto timed = time_path(outcome->path, scene, TimingSettings{});
  ASSERT_TRUE(timed) << timed.error().what();
  expect_within_limits(scene, outcome->path, *timed);
  ASSERT_EQ(timed->actors.size(), scene.actors.size());
  for (const auto& actor : timed->actors) EXPECT_EQ(actor.samples.size(), timed->frames.size());
  for (std::size_t n = 0; n < timed->frames.size(); ++n) {
    EXPECT_FALSE(planner->model().link_break(timed->frames[n])) << "frame " << n;
    EXPECT_FALSE(planner->data().collision(timed->frames[n], false)) << "frame " << n;
  }
}

TEST(Timing, PlannedTrayPathStaysFreeAndLinkedAtEveryFrame) {
  expect_timed_plan_valid(testing::load_test_scene(testing::narrow_doors_yaml(3), "timing_doors"));
}

TEST(Timing, TwoPortersShareOneClockAndKeepThePlateInReach) {
  expect_timed_plan_valid(testing::load_test_scene(testing::two_porters_yaml(2), "timing_porters"));
}

TEST(Timing, StartEqualToGoalIsAStillTrajectory) {
  const auto scene = testing::load_test_scene(testing::narrow_doors_yaml(1), "timing_still");
  PlannedPath path;
  path.waypoints = {Configuration{{{1, 2, 0.5}}}, Configuration{{{1, 2, 0.5}}}};
  auto timed = time_path(path, scene, TimingSettings{});
  ASSERT_TRUE(timed);
  EXPECT_EQ(timed->frames.size(), 2u);
  EXPECT_EQ(timed->actors[0].samples[1].v, 0.0);
}

TEST(Timing, BadSettingsAndLimitsAreRefused) {
  auto scene = testing::load_test_scene(testing::narrow_doors_yaml(1), "timing_bad");
  const PlannedPath path = single_piece(scene, {-5, 0, 0}, {0, 0, 0});
  TimingSettings settings;
  settings.fps = 0;
  EXPECT_EQ(time_path(path, scene, settings).error().code, core::ErrorCode::kBadInput);
  scene.actors[0].limits.max_acceleration = 0;
  auto refused = time_path(path, scene, TimingSettings{});
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().what().find("limits must be positive"), std::string::npos);
  EXPECT_EQ(time_path(PlannedPath{}, scene, TimingSettings{}).error().code, core::ErrorCode::kBadInput);
}

// However slow the actors, a trajectory has at most kMaxTrajectoryFrames: a
// longer one is refused naming the scene and the slowest actor, never
// allocated.
TEST(Timing, AMotionLongerThanTheFrameCapIsRefused) {
  auto scene = testing::load_test_scene(testing::narrow_doors_yaml(1), "timing_cap");
  const PlannedPath path = single_piece(scene, {-5, 0, 0}, {0, 0, 0});
  TimingSettings settings;
  settings.fps = 240.0;
  scene.actors[0].limits.max_speed = 0.05;  // 5 m in 100 s: 24,000 frames, within the cap
  ASSERT_TRUE(time_path(path, scene, settings));
  scene.actors[0].limits.max_speed = 0.02;  // 250 s: 60,000 frames
  auto refused = time_path(path, scene, settings);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().code, core::ErrorCode::kBadInput);
  EXPECT_EQ(refused.error().file, scene.file.string());
  EXPECT_EQ(refused.error().line, scene.actors[0].line);
  EXPECT_NE(refused.error().message.find("frames at 240 fps, over the cap of 36000"), std::string::npos)
      << refused.error().what();
}

}  // namespace
}  // namespace eugene::planning
