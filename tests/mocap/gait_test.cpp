#include "mocap/gait.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "mocap/clip_report.h"
#include "tests/support/test_paths.h"

namespace eugene::mocap {
namespace {

using core::Vec2;

// A synthetic walker whose contacts, speed and turn rate are known by
// construction. Everything is a function of "gait time" tau; `clock` maps
// clip time to tau (a pause freezes it).
struct Footstep {
  double strike = 0.0, toe_off = 0.0;  // [s, gait time] stance interval
  Vec2 position = Vec2::Zero();        // [m, world] ankle on the floor
  double yaw = 0.0;                    // [rad] foot direction
};

struct RootState {
  Vec2 position;   // [m, world]
  double heading;  // [rad]
};

struct Walker {
  double fps = 30.0;
  double duration = 10.0;  // [s, clip time]
  double floor = 0.02;     // [m] floor height, not zero on purpose
  std::function<RootState(double)> root;
  std::function<double(double)> clock = [](double t) { return t; };
  std::vector<Footstep> left, right;
};

constexpr double kPelvisHeight = 0.95, kAnkleHeight = 0.08, kToeHeight = 0.03, kFootLength = 0.13;
constexpr double kHipWidth = 0.1, kSwingHeight = 0.12;

Quat yaw(double angle) { return Quat(Eigen::AngleAxisd(angle, Vec3::UnitZ())); }

// Ankle and toe [m, world] of a foot at gait time tau: planted during a
// stance, a smooth arc between stances, standing before the first and after
// the last.
std::pair<Vec3, Vec3> foot_at(const std::vector<Footstep>& steps, double tau, double floor) {
  auto at = [&](Vec2 xy, double foot_yaw, double lift) {
    const Vec3 ankle(xy.x(), xy.y(), floor + kAnkleHeight + lift);
    const Vec3 toe = ankle + Vec3(kFootLength * std::cos(foot_yaw), kFootLength * std::sin(foot_yaw),
                                  kToeHeight - kAnkleHeight);
    return std::pair{ankle, toe};
  };
  if (tau <= steps.front().toe_off) return at(steps.front().position, steps.front().yaw, 0.0);
  for (std::size_t i = 0; i + 1 < steps.size(); ++i) {
    const Footstep &a = steps[i], &b = steps[i + 1];
    if (tau > b.toe_off) continue;
    if (tau >= b.strike) return at(b.position, b.yaw, 0.0);
    const double s = (tau - a.toe_off) / (b.strike - a.toe_off);
    const double smooth = s * s * (3.0 - 2.0 * s);
    return at(a.position + smooth * (b.position - a.position), a.yaw + smooth * (b.yaw - a.yaw),
              kSwingHeight * std::sin(core::kPi * s));
  }
  return at(steps.back().position, steps.back().yaw, 0.0);
}

Skeleton walker_skeleton() {
  Skeleton s;
  auto add = [&](std::string name, int parent, Vec3 offset) {
    s.joints.push_back(Joint{std::move(name), parent, offset, {}, std::nullopt});
  };
  add("pelvis", -1, Vec3::Zero());
  add("hip_l", 0, Vec3(0, kHipWidth, -0.05));
  add("knee_l", 1, Vec3(0, 0, -0.42));
  add("ankle_l", 2, Vec3(0, 0, -0.40));
  add("toe_l", 3, Vec3(kFootLength, 0, -0.05));
  add("hip_r", 0, Vec3(0, -kHipWidth, -0.05));
  add("knee_r", 5, Vec3(0, 0, -0.42));
  add("ankle_r", 6, Vec3(0, 0, -0.40));
  add("toe_r", 7, Vec3(kFootLength, 0, -0.05));
  add("head", 0, Vec3(0, 0, 0.6));
  return s;
}

JointRoles walker_roles() {
  JointRoles roles;
  roles.pelvis = 0;
  roles.left_leg = {1, 2, 3, 4};
  roles.right_leg = {5, 6, 7, 8};
  roles.head = 9;
  return roles;
}

Clip make_clip(const Walker& walker) {
  Clip clip;
  clip.name = "synthetic";
  clip.skeleton = walker_skeleton();
  clip.fps = walker.fps;
  const int n = static_cast<int>(std::floor(walker.duration * walker.fps + 1e-9)) + 1;
  for (int f = 0; f < n; ++f) {
    const double tau = walker.clock(f / walker.fps);
    const RootState root = walker.root(tau);
    Pose pose = rest_pose(clip.skeleton);
    const Quat r = yaw(root.heading);
    const Vec3 pelvis(root.position.x(), root.position.y(), walker.floor + kPelvisHeight);
    pose.translations[0] = pelvis;
    pose.rotations[0] = r;
    // Joints below the pelvis keep identity rotations, so each local
    // translation is the world difference seen in the pelvis frame.
    for (const auto& [steps, hip] : {std::pair{&walker.left, 1}, std::pair{&walker.right, 5}}) {
      const auto [ankle, toe] = foot_at(*steps, tau, walker.floor);
      const Vec3 knee =
          pelvis + r * (clip.skeleton.joints[hip].offset + clip.skeleton.joints[hip + 1].offset);
      pose.translations[hip + 2] = r.conjugate() * (ankle - knee);
      pose.translations[hip + 3] = r.conjugate() * (toe - ankle);
    }
    clip.frames.push_back(std::move(pose));
  }
  return clip;
}

// Footsteps of a periodic gait: left strikes at first_strike + k * period,
// right half a period later, each stance `stance` of the period, placed
// under the hip at mid-stance.
void add_periodic_steps(Walker& walker, double first_strike, double period, double stance, int cycles) {
  for (int side = 0; side < 2; ++side) {
    auto& steps = side == 0 ? walker.left : walker.right;
    const double lateral = side == 0 ? kHipWidth : -kHipWidth;
    for (int k = 0; k < cycles; ++k) {
      Footstep step;
      step.strike = first_strike + (k + 0.5 * side) * period;
      step.toe_off = step.strike + stance * period;
      const RootState mid = walker.root(0.5 * (step.strike + step.toe_off));
      step.position = mid.position + lateral * Vec2(-std::sin(mid.heading), std::cos(mid.heading));
      step.yaw = mid.heading;
      steps.push_back(step);
    }
  }
}

// Constant speed v [m/s] and turn rate omega [rad/s] from the origin along +X.
std::function<RootState(double)> arc(double v, double omega) {
  return [v, omega](double t) {
    if (std::abs(omega) < 1e-12) return RootState{Vec2(v * t, 0.0), 0.0};
    const double a = omega * t;
    return RootState{Vec2(v / omega * std::sin(a), v / omega * (1.0 - std::cos(a))), a};
  };
}

struct SteadyCase {
  double fps, v, omega, period;
};

class SteadyWalk : public ::testing::TestWithParam<SteadyCase> {};

TEST_P(SteadyWalk, CyclesMatchTheConstruction) {
  const SteadyCase c = GetParam();
  Walker walker;
  walker.fps = c.fps;
  walker.duration = 8.0;
  walker.root = arc(c.v, c.omega);
  add_periodic_steps(walker, -0.7, c.period, 0.6, 12);
  const auto gait = analyse_gait(make_clip(walker), walker_roles());
  ASSERT_TRUE(gait) << gait.error().what();

  EXPECT_NEAR(gait->floor_height, walker.floor + kToeHeight, 1e-6);
  ASSERT_GE(gait->steady_count(), 5);
  for (const GaitCycle& cycle : gait->cycles) {
    if (!cycle.steady) {
      // Only cycles reaching the clip's ends may be flagged here.
      EXPECT_TRUE(cycle.issue.find("touches") != std::string::npos) << cycle.issue;
      continue;
    }
    EXPECT_NEAR(cycle.duration, c.period, 0.5 / c.fps);
    EXPECT_NEAR(cycle.v, c.v, 0.005 * c.v);
    EXPECT_NEAR(cycle.omega, c.omega, 1e-6);
    // Detection delays strikes and toe-offs by a few frames, alike for both feet.
    EXPECT_NEAR(cycle.right_strike_phase, 0.5, 0.02);
    EXPECT_NEAR(cycle.left_stance.end, 0.6, 0.08);
    EXPECT_DOUBLE_EQ(cycle.right_stance.start, cycle.right_strike_phase);
    EXPECT_NEAR(cycle.right_stance.end, 0.1, 0.08);  // wraps: stance from 0.5 past 1 to 0.1
  }
  // Contacts alternate: between two left strikes exactly one right strike.
  std::vector<std::pair<int, char>> strikes;
  for (int f : gait->left_strikes) strikes.push_back({f, 'L'});
  for (int f : gait->right_strikes) strikes.push_back({f, 'R'});
  std::sort(strikes.begin(), strikes.end());
  for (std::size_t i = 1; i < strikes.size(); ++i) EXPECT_NE(strikes[i].second, strikes[i - 1].second);
}

INSTANTIATE_TEST_SUITE_P(Gait, SteadyWalk,
                         ::testing::Values(SteadyCase{30, 1.2, 0.4, 1.1}, SteadyCase{120, 0.7, -0.6, 1.3},
                                           SteadyCase{30, 1.5, 0.0, 1.0}, SteadyCase{120, 1.0, 0.0, 1.1},
                                           SteadyCase{30, 0.4, 1.0, 1.4}));

// Root moving along +X with speed rising linearly from 0 to v over [t0, t1].
std::function<RootState(double)> ramp_up(double v, double t0, double t1) {
  return [=](double t) {
    double s = 0.0;
    if (t > t1) {
      s = v * (t1 - t0) / 2.0 + v * (t - t1);
    } else if (t > t0) {
      s = v * (t - t0) * (t - t0) / (2.0 * (t1 - t0));
    }
    return RootState{Vec2(s, 0.0), 0.0};
  };
}

TEST(Gait, StartFromStandingIsFlaggedThenSteady) {
  Walker walker;
  walker.duration = 9.0;
  walker.root = ramp_up(1.2, 1.0, 2.5);
  add_periodic_steps(walker, 0.6, 1.0, 0.6, 9);
  const auto gait = analyse_gait(make_clip(walker), walker_roles());
  ASSERT_TRUE(gait) << gait.error().what();
  ASSERT_FALSE(gait->cycles.empty());
  EXPECT_FALSE(gait->cycles.front().steady);
  EXPECT_NE(gait->cycles.front().issue.find("starts slow"), std::string::npos) << gait->cycles.front().issue;
  EXPECT_GE(gait->steady_count(), 3);
  for (const GaitCycle& cycle : gait->cycles) {
    if (cycle.steady) {
      EXPECT_NEAR(cycle.v, 1.2, 0.06);
    }
  }
}

TEST(Gait, StopIsFlagged) {
  Walker walker;
  walker.duration = 9.0;
  // Time reversed start: the walker slows to a stop at t = 6 and stands.
  const auto up = ramp_up(1.2, 1.0, 3.0);
  walker.root = [up](double t) { return RootState{Vec2(-up(7.0 - t).position.x(), 0.0), 0.0}; };
  add_periodic_steps(walker, -0.8, 1.0, 0.6, 7);
  const auto gait = analyse_gait(make_clip(walker), walker_roles());
  ASSERT_TRUE(gait) << gait.error().what();
  ASSERT_FALSE(gait->cycles.empty());
  const GaitCycle& last = gait->cycles.back();
  EXPECT_FALSE(last.steady);
  EXPECT_NE(last.issue.find("ends slow"), std::string::npos) << last.issue;
  for (const GaitCycle& cycle : gait->cycles) {
    if (cycle.steady) {
      EXPECT_NEAR(cycle.v, 1.2, 0.06);
    }
  }
}

TEST(Gait, WalkingBackwardIsSaidSoNotAsAPercentage) {
  Walker walker;
  walker.duration = 8.0;
  walker.root = arc(-1.0, 0.0);  // facing +X, going toward -X
  add_periodic_steps(walker, 0.3, 1.0, 0.6, 8);
  const auto gait = analyse_gait(make_clip(walker), walker_roles());
  ASSERT_TRUE(gait) << gait.error().what();
  ASSERT_FALSE(gait->cycles.empty());
  for (const GaitCycle& cycle : gait->cycles) {
    EXPECT_FALSE(cycle.steady);
    EXPECT_EQ(cycle.issue.find('%'), std::string::npos) << cycle.issue;
  }
  int said = 0;
  for (const GaitCycle& cycle : gait->cycles)
    said += cycle.issue.find("does not walk forward") != std::string::npos;
  EXPECT_GT(said, 0);
}

// A pause longer than a cycle, and a shorter one caught by the double-support limit.
class PausedWalk : public ::testing::TestWithParam<double> {};

TEST_P(PausedWalk, PauseIsFlagged) {
  const double pause = GetParam();
  Walker walker;
  walker.duration = 10.0;
  walker.root = arc(1.0, 0.0);
  add_periodic_steps(walker, -0.7, 1.0, 0.6, 12);
  // Freeze in double support (just after the left strike at tau = 4.3) for 2 s.
  constexpr double kPauseAt = 4.35;
  walker.clock = [pause](double t) {
    return t < kPauseAt ? t : (t < kPauseAt + pause ? kPauseAt : t - pause);
  };
  const auto gait = analyse_gait(make_clip(walker), walker_roles());
  ASSERT_TRUE(gait) << gait.error().what();
  int paused = 0;
  for (const GaitCycle& cycle : gait->cycles) {
    const bool spans_pause = cycle.start_frame < (kPauseAt + pause) * 30 && cycle.end_frame > kPauseAt * 30;
    if (spans_pause) {
      EXPECT_FALSE(cycle.steady);
      EXPECT_TRUE(cycle.issue.find("pause") != std::string::npos ||
                  cycle.issue.find("longer") != std::string::npos)
          << cycle.issue;
      ++paused;
    } else if (cycle.steady) {
      EXPECT_NEAR(cycle.v, 1.0, 0.005);
      EXPECT_NEAR(cycle.duration, 1.0, 0.02);
    }
  }
  EXPECT_EQ(paused, 1);
  EXPECT_GE(gait->steady_count(), 3);
}

INSTANTIATE_TEST_SUITE_P(Gait, PausedWalk, ::testing::Values(2.0, 0.9));

TEST(Gait, TooShortClipHasNoCycles) {
  Walker walker;
  walker.duration = 0.5;
  walker.root = arc(1.0, 0.0);
  add_periodic_steps(walker, -0.7, 1.0, 0.6, 3);
  const auto gait = analyse_gait(make_clip(walker), walker_roles());
  ASSERT_TRUE(gait);
  EXPECT_TRUE(gait->cycles.empty());
  EXPECT_EQ(gait->left_contact.size(), 16u);
}

TEST(Gait, MissingRolesAreBadInput) {
  Walker walker;
  walker.duration = 2.0;
  walker.root = arc(1.0, 0.0);
  add_periodic_steps(walker, -0.7, 1.0, 0.6, 4);
  JointRoles roles = walker_roles();
  roles.left_leg.ankle = -1;
  const auto gait = analyse_gait(make_clip(walker), roles);
  ASSERT_FALSE(gait);
  EXPECT_EQ(gait.error().code, core::ErrorCode::kBadInput);
}

// Real captures: the Bandai Namco set (30 fps, 22 joints) and CMU (120 fps).
ClipReport read_shared(const std::string& relative) {
  const auto report = inspect_clip(testing::shared_dir() / "mocap" / relative);
  EXPECT_TRUE(report) << report.error().what();
  return report ? *report : ClipReport{};
}

// Properties every real walk must have: strikes alternate, and each steady
// cycle has one right strike and both feet's stances of a plausible length.
void expect_walking(const ClipReport& report) {
  const GaitAnalysis& gait = report.gait;
  std::vector<std::pair<int, char>> strikes;
  for (int f : gait.left_strikes) strikes.push_back({f, 'L'});
  for (int f : gait.right_strikes) strikes.push_back({f, 'R'});
  std::sort(strikes.begin(), strikes.end());
  for (std::size_t i = 1; i < strikes.size(); ++i) {
    EXPECT_NE(strikes[i].second, strikes[i - 1].second) << report.file << " frame " << strikes[i].first;
  }
  auto length = [](const PhaseInterval& p) {
    return p.end >= p.start ? p.end - p.start : p.end + 1.0 - p.start;
  };
  for (const GaitCycle& c : gait.cycles) {
    if (!c.steady) continue;
    EXPECT_GT(c.right_strike_phase, 0.3) << report.file;
    EXPECT_LT(c.right_strike_phase, 0.7) << report.file;
    EXPECT_GT(length(c.left_stance), 0.3) << report.file << " cycle at " << c.start_frame;
    EXPECT_LT(length(c.left_stance), 0.8) << report.file << " cycle at " << c.start_frame;
    EXPECT_GT(length(c.right_stance), 0.3) << report.file << " cycle at " << c.start_frame;
    EXPECT_LT(length(c.right_stance), 0.8) << report.file << " cycle at " << c.start_frame;
  }
}

// Pelvis path length on the floor over frames [a, b] [m].
double path_length(const GaitAnalysis& gait, int a, int b) {
  double length = 0.0;
  for (int f = a; f < b; ++f) length += (gait.root_xy[f + 1] - gait.root_xy[f]).norm();
  return length;
}

class BandaiStraightWalk : public ::testing::TestWithParam<const char*> {};

TEST_P(BandaiStraightWalk, CycleSpeedsMatchTheRootPath) {
  EUGENE_REQUIRE_SHARED();
  const ClipReport report = read_shared(std::string("bandai-namco-2/dataset-2_walk_") + GetParam() + ".bvh");
  const GaitAnalysis& gait = report.gait;
  ASSERT_GE(gait.steady_count(), 4) << report.file;
  expect_walking(report);
  double weighted_v = 0.0, steady_time = 0.0;
  for (const GaitCycle& c : gait.cycles) {
    if (!c.steady) continue;
    weighted_v += c.v * c.duration;
    steady_time += c.duration;
    // v is the forward speed; the path also has the pelvis' sideways sway.
    EXPECT_NEAR(c.v, path_length(gait, c.start_frame, c.end_frame) / c.duration, 0.05 * c.v) << report.file;
    EXPECT_LT(std::abs(c.omega), 0.3) << report.file;
  }
  // The clip's speed along its path: the root's path measured from one left
  // heel strike to the next (same phase, so the step-to-step sway of the
  // pelvis cancels), over the steady part of the clip.
  double travelled = 0.0, travel_time = 0.0;
  for (const GaitCycle& c : gait.cycles) {
    if (!c.steady) continue;
    travelled += (gait.root_xy[c.end_frame] - gait.root_xy[c.start_frame]).norm();
    travel_time += c.duration;
  }
  const double clip_speed = travelled / travel_time;
  EXPECT_NEAR(weighted_v / steady_time, clip_speed, 0.05 * clip_speed) << report.file;
  // The issue's figure: steady cycles within 10 % of the clip's speed. The
  // elderly actors change pace by more than that within a clip (0.54 to
  // 0.73 m/s in elderly_004); such a cycle must follow the root's own speed
  // over its span instead, which the loop above checks to 5 %.
  int paced = 0;
  for (const GaitCycle& c : gait.cycles) {
    if (!c.steady) continue;
    // Cycle ends are at the same phase, so the chord has no sway in it.
    const double local = (gait.root_xy[c.end_frame] - gait.root_xy[c.start_frame]).norm() / c.duration;
    if (std::abs(local - clip_speed) > 0.1 * clip_speed) {
      ++paced;
      continue;
    }
    EXPECT_NEAR(c.v, clip_speed, 0.1 * clip_speed) << report.file << " cycle at " << c.start_frame;
  }
  EXPECT_LE(paced, 2) << report.file << ": the actor changes pace in too many cycles";
}

INSTANTIATE_TEST_SUITE_P(Gait, BandaiStraightWalk,
                         ::testing::Values("active_001", "active_002", "elderly_001", "elderly_004",
                                           "exhausted_001", "exhausted_003"));

struct TurnCase {
  const char* file;
  double sign;  // +1 left, -1 right
};

class RealTurn : public ::testing::TestWithParam<TurnCase> {};

TEST_P(RealTurn, OmegaHasTheTurnsSign) {
  EUGENE_REQUIRE_SHARED();
  const TurnCase turn = GetParam();
  const ClipReport report = read_shared(turn.file);
  ASSERT_GE(report.gait.steady_count(), 1) << report.file;
  expect_walking(report);
  double strongest = 0.0, turned = 0.0;
  for (const GaitCycle& c : report.gait.cycles) {
    if (!c.steady) continue;
    if (std::abs(c.omega) > std::abs(strongest)) strongest = c.omega;
    turned += c.omega * c.duration;
    // Straight cycles before and after the turn wobble, never turn the other way.
    EXPECT_GT(turn.sign * c.omega, -0.3) << report.file << " cycle at " << c.start_frame;
  }
  EXPECT_GT(turn.sign * strongest, 0.7) << report.file;
  EXPECT_GT(turn.sign * turned, 0.5) << report.file;  // of the ~1.6 rad turn, the steady cycles cover most
}

INSTANTIATE_TEST_SUITE_P(
    Gait, RealTurn,
    ::testing::Values(TurnCase{"bandai-namco-2/dataset-2_walk-turn-left_active_001.bvh", 1},
                      TurnCase{"bandai-namco-2/dataset-2_walk-turn-left_elderly_005.bvh", 1},
                      TurnCase{"bandai-namco-2/dataset-2_walk-turn-left_exhausted_004.bvh", 1},
                      TurnCase{"bandai-namco-2/dataset-2_walk-turn-left_exhausted_006.bvh", 1},
                      TurnCase{"bandai-namco-2/dataset-2_walk-turn-right_active_004.bvh", -1},
                      TurnCase{"bandai-namco-2/dataset-2_walk-turn-right_elderly_003.bvh", -1},
                      TurnCase{"bandai-namco-2/dataset-2_walk-turn-right_exhausted_002.bvh", -1},
                      TurnCase{"bandai-namco-2/dataset-2_walk-turn-right_exhausted_004.bvh", -1},
                      TurnCase{"cmu/69_20.bvh", -1}, TurnCase{"cmu/69_25.bvh", 1}));

TEST(Gait, CmuStraightWalkAt120Fps) {
  EUGENE_REQUIRE_SHARED();
  const ClipReport report = read_shared("cmu/35_07.bvh");
  ASSERT_DOUBLE_EQ(report.clip.fps, 120.0);
  ASSERT_GE(report.gait.steady_count(), 2);
  expect_walking(report);
  for (const GaitCycle& c : report.gait.cycles) {
    if (!c.steady) continue;
    EXPECT_NEAR(c.v, path_length(report.gait, c.start_frame, c.end_frame) / c.duration, 0.05 * c.v);
    EXPECT_NEAR(c.duration, 1.1, 0.2);  // a normal walking cadence, not a doubled or halved one
    EXPECT_LT(std::abs(c.omega), 0.3);
  }
}

}  // namespace
}  // namespace eugene::mocap
