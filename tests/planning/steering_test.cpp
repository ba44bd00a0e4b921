#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <vector>

#include <gtest/gtest.h>
#ifdef EUGENE_WITH_OMPL
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#endif

#include "core/geometry.h"
#include "core/rng.h"
#include "planning/bezier_steering.h"
#include "planning/reeds_shepp.h"

namespace eugene::planning {
namespace {

using core::kPi;
using core::Vec2;
using core::wrap_angle;

constexpr double kExact = 1e-9;

Pose2 random_pose(core::Rng& rng, double extent) {
  return {rng.uniform(-extent, extent), rng.uniform(-extent, extent), rng.uniform(-kPi, kPi)};
}

void expect_same_pose(const Pose2& got, const Pose2& want, double tolerance) {
  EXPECT_NEAR(got.x, want.x, tolerance);
  EXPECT_NEAR(got.y, want.y, tolerance);
  EXPECT_NEAR(wrap_angle(got.theta - want.theta), 0.0, tolerance);
}

bool same_pose(const Pose2& a, const Pose2& b, double tolerance) {
  return std::abs(a.x - b.x) <= tolerance && std::abs(a.y - b.y) <= tolerance &&
         std::abs(wrap_angle(a.theta - b.theta)) <= tolerance;
}

// ---------------------------------------------------------------- Bézier

void expect_point_at(const CurvePoint& point, const Pose2& pose) {
  EXPECT_NEAR(point.position.x(), pose.x, kExact);
  EXPECT_NEAR(point.position.y(), pose.y, kExact);
  EXPECT_NEAR(wrap_angle(point.heading - pose.theta), 0.0, kExact);
}

// Forward-only and within the curvature bound, checked at dense samples of
// the parameter independently of the curve's own peak search.
void expect_admissible(const BezierCurve& curve, double kappa_max) {
  constexpr int kSamples = 4000;
  CurvePoint previous = curve.at_parameter(0.0);
  for (int i = 1; i <= kSamples; ++i) {
    const CurvePoint point = curve.at_parameter(static_cast<double>(i) / kSamples);
    ASSERT_LE(std::abs(point.curvature), kappa_max * (1 + 1e-9)) << "at u = " << i / double(kSamples);
    // The step taken moves along the heading the actor faces, at both ends of the step.
    const Vec2 step = point.position - previous.position;
    ASSERT_GT(step.dot(Vec2(std::cos(previous.heading), std::sin(previous.heading))), 0.0);
    ASSERT_GT(step.dot(Vec2(std::cos(point.heading), std::sin(point.heading))), 0.0);
    previous = point;
  }
}

TEST(BezierSteering, RandomCurvesEndExactlyGoForwardAndRespectTheBound) {
  core::Rng rng(20261213);
  int found = 0;
  for (int i = 0; i < 300; ++i) {
    const BezierSettings settings{.kappa_max = rng.uniform(0.5, 4.0),
                                  .bending_weight = rng.uniform(0.0, 2.0)};
    const Pose2 from = random_pose(rng, 5.0), to = random_pose(rng, 5.0);
    const auto curve = steer_bezier(from, to, settings);
    if (!curve) continue;
    ++found;
    expect_point_at(curve->at_parameter(0.0), from);
    expect_point_at(curve->at_parameter(1.0), to);
    expect_point_at(curve->at_length(0.0), from);
    expect_point_at(curve->at_length(curve->length()), to);
    EXPECT_LE(curve->max_abs_curvature(), settings.kappa_max);
    expect_admissible(*curve, settings.kappa_max);
  }
  std::cout << "Bézier: " << found << " of 300 random pairs have a local path\n";
  EXPECT_GT(found, 100);
}

// The search's exact test against the curve's sampled and refined maximum:
// they agree on every random control polygon except where the maximum is
// within a part in 10^6 of the bound (rounding), and cusps fail both.
TEST(BezierSteering, ExactCurvatureTestAgreesWithTheMeasuredMaximum) {
  core::Rng rng(20261223);
  int within = 0, beyond = 0;
  for (int i = 0; i < 20000; ++i) {
    std::array<Vec2, 4> control;
    for (Vec2& p : control) p = Vec2(rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0));
    const BezierCurve curve(control);
    const double peak = curve.max_abs_curvature();
    const double kappa_max = rng.uniform(0.3, 6.0);
    if (std::abs(peak - kappa_max) < 1e-6 * kappa_max) continue;
    const bool below = peak < kappa_max;
    EXPECT_EQ(curve.within_curvature_bound(kappa_max), below)
        << "polygon " << i << ": measured peak " << peak << ", bound " << kappa_max;
    (below ? within : beyond) += 1;
  }
  // Both verdicts are exercised.
  EXPECT_GT(within, 1000);
  EXPECT_GT(beyond, 1000);
  // A straight cusp (the curve runs out and back along X) has κ = 0 but reverses.
  const BezierCurve cusp({Vec2(0, 0), Vec2(2, 0), Vec2(-2, 0), Vec2(-1, 0)});
  EXPECT_FALSE(cusp.within_curvature_bound(100.0));
}

TEST(BezierSteering, GoalsAheadAlwaysHaveAPath) {
  core::Rng rng(7);
  const BezierSettings settings{.kappa_max = 2.0};
  for (int i = 0; i < 200; ++i) {
    // Within ±45° of the start's heading, 2–6 m away, facing within ±45° of the way there.
    const double bearing = rng.uniform(-kPi / 4, kPi / 4), distance = rng.uniform(2.0, 6.0);
    const Pose2 from{rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-kPi, kPi)};
    const double direction = from.theta + bearing;
    const Pose2 to{from.x + distance * std::cos(direction), from.y + distance * std::sin(direction),
                   wrap_angle(direction + rng.uniform(-kPi / 4, kPi / 4))};
    const auto curve = steer_bezier(from, to, settings);
    ASSERT_TRUE(curve.has_value()) << "pair " << i;
    expect_admissible(*curve, settings.kappa_max);
  }
}

TEST(BezierSteering, GoalBehindWithATightBoundHasNoLocalPath) {
  const BezierSettings settings{.kappa_max = 1.0};
  // Straight behind: every cubic with these end tangents reverses on the X axis.
  EXPECT_FALSE(steer_bezier({0, 0, 0}, {-1, 0, 0}, settings).has_value());
  EXPECT_FALSE(steer_bezier({0, 0, 0}, {-2, 0.1, 0.1}, settings).has_value());
  // Sideways by far less than a turning diameter, facing the same way.
  EXPECT_FALSE(steer_bezier({0, 0, 0}, {0.05, 0.3, 0}, BezierSettings{.kappa_max = 0.5}).has_value());
}

TEST(BezierSteering, NonFiniteConfigurationsHaveNoLocalPath) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(steer_bezier({0, 0, 0}, {nan, 0, 0}, {}).has_value());
  EXPECT_FALSE(BezierSettings{.kappa_max = 0.0}.validate().empty());
  EXPECT_FALSE(BezierSettings{.bending_weight = -1.0}.validate().empty());
  EXPECT_TRUE(BezierSettings{}.validate().empty());
}

TEST(BezierSteering, StraightAheadIsTheSegment) {
  const auto curve = steer_bezier({1, 2, 0.5}, {1 + 3 * std::cos(0.5), 2 + 3 * std::sin(0.5), 0.5}, {});
  ASSERT_TRUE(curve.has_value());
  EXPECT_NEAR(curve->length(), 3.0, 1e-9);
  EXPECT_NEAR(curve->max_abs_curvature(), 0.0, 1e-9);
}

TEST(BezierSteering, StayingPutIsAZeroLengthCurve) {
  const auto curve = steer_bezier({1, 2, 0.5}, {1, 2, 0.5}, {});
  ASSERT_TRUE(curve.has_value());
  EXPECT_EQ(curve->length(), 0.0);
  const auto points = curve->sample(0.1);
  ASSERT_EQ(points.size(), 2u);
  expect_point_at(points.front(), {1, 2, 0.5});
  expect_point_at(points.back(), {1, 2, 0.5});
}

TEST(BezierSteering, SamplesAreEvenlySpacedInArcLengthAndEndExactly) {
  const Pose2 from{0, 0, 0}, to{4, 2, kPi / 2};
  const auto curve = steer_bezier(from, to, {});
  ASSERT_TRUE(curve.has_value());
  const double resolution = 0.05;
  const auto points = curve->sample(resolution);
  expect_point_at(points.front(), from);
  expect_point_at(points.back(), to);
  const double spacing = curve->length() / static_cast<double>(points.size() - 1);
  EXPECT_LE(spacing, resolution);
  // Arc length between samples, measured by fine chords, equals the spacing.
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const double u0 = curve->parameter_at_length(spacing * i),
                 u1 = curve->parameter_at_length(spacing * (i + 1));
    double arc = 0.0;
    Vec2 last = curve->at_parameter(u0).position;
    for (int k = 1; k <= 200; ++k) {
      const Vec2 p = curve->at_parameter(u0 + (u1 - u0) * k / 200).position;
      arc += (p - last).norm();
      last = p;
    }
    EXPECT_NEAR(arc, spacing, 1e-6);
  }
}

TEST(BezierSteering, SameInputsGiveTheSameCurve) {
  const Pose2 from{0.3, -1, 2.0}, to{-2, 1, 2.5};
  const auto a = steer_bezier(from, to, {}), b = steer_bezier(from, to, {});
  ASSERT_TRUE(a && b);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(a->control_points()[i], b->control_points()[i]);
}

// ---------------------------------------------------------------- Reeds–Shepp

ReedsSheppPath shortest(const Pose2& a, const Pose2& b, double r) {
  auto path = reeds_shepp_shortest(a, b, r);
  EXPECT_TRUE(path.has_value());
  return *path;
}

TEST(ReedsShepp, PathsEndExactlyAtTheGoal) {
  core::Rng rng(11);
  for (int i = 0; i < 10000; ++i) {
    const double r = rng.uniform(0.3, 3.0);
    const Pose2 a = random_pose(rng, 6.0), b = random_pose(rng, 6.0);
    const ReedsSheppPath path = shortest(a, b, r);
    ASSERT_TRUE(same_pose(path.end(), b, kExact)) << i << " " << path.word();
    const auto poses = path.sample(0.1);
    expect_same_pose(poses.front(), a, 0.0);
    expect_same_pose(poses.back(), b, kExact);
    // Bounds any path obeys: the straight-line distance, and the heading change at radius r.
    EXPECT_GE(path.length(), std::hypot(b.x - a.x, b.y - a.y) - 1e-12);
    EXPECT_GE(path.length(), r * std::abs(wrap_angle(b.theta - a.theta)) - 1e-12);
  }
}

TEST(ReedsShepp, SamplesAreAtMostTheResolutionApartAndFollowTheArcs) {
  const double r = 1.5, resolution = 0.05;
  const ReedsSheppPath path = shortest({0, 0, 0}, {-1, 2, 2.5}, r);
  const auto poses = path.sample(resolution);
  for (std::size_t i = 0; i + 1 < poses.size(); ++i) {
    const double step = std::hypot(poses[i + 1].x - poses[i].x, poses[i + 1].y - poses[i].y);
    EXPECT_LE(step, resolution + 1e-12);
    // Heading changes no faster than the turning radius allows.
    EXPECT_LE(std::abs(wrap_angle(poses[i + 1].theta - poses[i].theta)) * r, resolution + 1e-9);
  }
}

TEST(ReedsShepp, ReversingTheQueryGivesTheSameLength) {
  core::Rng rng(12);
  for (int i = 0; i < 10000; ++i) {
    const Pose2 a = random_pose(rng, 4.0), b = random_pose(rng, 4.0);
    ASSERT_NEAR(shortest(a, b, 1.0).length(), shortest(b, a, 1.0).length(), 1e-9) << i;
  }
}

TEST(ReedsShepp, RejectsBadInput) {
  EXPECT_FALSE(reeds_shepp_shortest({}, {1, 0, 0}, 0.0).has_value());
  EXPECT_FALSE(reeds_shepp_shortest({}, {1, 0, 0}, -1.0).has_value());
  EXPECT_FALSE(reeds_shepp_shortest({}, {std::numeric_limits<double>::infinity(), 0, 0}, 1.0).has_value());
  EXPECT_EQ(reeds_shepp_shortest({}, {1, 0, 0}, 0.0).error().code, core::ErrorCode::kBadInput);
}

TEST(ReedsShepp, StaysPutAndDrivesStraight) {
  EXPECT_NEAR(shortest({1, 1, 1}, {1, 1, 1}, 2.0).length(), 0.0, 1e-12);
  EXPECT_NEAR(shortest({0, 0, 0}, {3, 0, 0}, 2.0).length(), 3.0, 1e-12);
  EXPECT_NEAR(shortest({0, 0, 0}, {-3, 0, 0}, 2.0).length(), 3.0, 1e-12);
  // A quarter turn on the circle: arc length r pi/2.
  EXPECT_NEAR(shortest({0, 0, 0}, {2, 2, kPi / 2}, 2.0).length(), kPi, 1e-12);
}

#ifdef EUGENE_WITH_OMPL
// Nearly coincident configurations are where the closed-form formulas are
// worst conditioned: a sideways offset of 1e-10 radii needs arcs of about
// 1e-5, and some formulas return words of 1e-9 that miss the goal by the
// offset itself. The path must still reach the goal and agree with OMPL.
TEST(ReedsShepp, NearlyCoincidentConfigurationsReachTheGoal) {
  namespace ob = ompl::base;
  ob::ReedsSheppStateSpace space(1.0);
  ob::State* sa = space.allocState();
  ob::State* sb = space.allocState();
  const Pose2 origin{0, 0, 0};
  sa->as<ob::SE2StateSpace::StateType>()->setXY(0, 0);
  sa->as<ob::SE2StateSpace::StateType>()->setYaw(0);
  for (const Pose2& goal : {Pose2{-3.6498881768892934e-11, -3.7063008282090921e-10, 1.402151826855725e-09},
                            Pose2{6.3267122066124322e-10, -1.3256743307519121e-10, -5.681715757552219e-10},
                            Pose2{1e-9, 0, 0}, Pose2{0, 0, 1e-9}, Pose2{1e-8, 1e-8, 0}}) {
    const ReedsSheppPath path = shortest(origin, goal, 1.0);
    EXPECT_TRUE(same_pose(path.end(), goal, 1e-11)) << path.word();
    sb->as<ob::SE2StateSpace::StateType>()->setXY(goal.x, goal.y);
    sb->as<ob::SE2StateSpace::StateType>()->setYaw(goal.theta);
    EXPECT_NEAR(path.length(), space.distance(sa, sb), 1e-6) << path.word();
  }
  space.freeState(sa);
  space.freeState(sb);
}
#endif

// Forward-only Dubins CSC lengths, built from the circles' common tangents
// (a different construction from the Reeds–Shepp formulas).
double mod_two_pi(double angle) {
  const double m = std::fmod(angle, 2 * kPi);
  return m < 0 ? m + 2 * kPi : m;
}

std::vector<double> dubins_csc_lengths(const Pose2& a, const Pose2& b, double r) {
  const Vec2 pa(a.x, a.y), pb(b.x, b.y);
  const Vec2 left_a = pa + r * Vec2(-std::sin(a.theta), std::cos(a.theta));
  const Vec2 right_a = pa + r * Vec2(std::sin(a.theta), -std::cos(a.theta));
  const Vec2 left_b = pb + r * Vec2(-std::sin(b.theta), std::cos(b.theta));
  const Vec2 right_b = pb + r * Vec2(std::sin(b.theta), -std::cos(b.theta));
  std::vector<double> lengths;
  // Outer tangents: the straight is parallel to the line of centres.
  for (const bool left : {true, false}) {
    const Vec2 d = left ? Vec2(left_b - left_a) : Vec2(right_b - right_a);
    const double beta = std::atan2(d.y(), d.x());
    const double turns = left ? mod_two_pi(beta - a.theta) + mod_two_pi(b.theta - beta)
                              : mod_two_pi(a.theta - beta) + mod_two_pi(beta - b.theta);
    lengths.push_back(d.norm() + r * turns);
  }
  // Inner tangents cross between circles at least 2r apart.
  for (const bool left_first : {true, false}) {
    const Vec2 d = left_first ? Vec2(right_b - left_a) : Vec2(left_b - right_a);
    if (d.norm() < 2 * r) continue;
    const double straight = std::sqrt(d.squaredNorm() - 4 * r * r);
    const double centre_angle = std::atan2(d.y(), d.x());
    const double beta =
        left_first ? centre_angle + std::atan2(2 * r, straight) : centre_angle - std::atan2(2 * r, straight);
    const double turns = left_first ? mod_two_pi(beta - a.theta) + mod_two_pi(beta - b.theta)
                                    : mod_two_pi(a.theta - beta) + mod_two_pi(b.theta - beta);
    lengths.push_back(straight + r * turns);
  }
  return lengths;
}

TEST(ReedsShepp, NeverLongerThanForwardOrBackwardDubinsPaths) {
  core::Rng rng(13);
  for (int i = 0; i < 5000; ++i) {
    const double r = rng.uniform(0.5, 2.0);
    const Pose2 a = random_pose(rng, 5.0), b = random_pose(rng, 5.0);
    const double rs = shortest(a, b, r).length();
    // Driving in reverse is driving forward with the heading turned around.
    const Pose2 a_back{a.x, a.y, a.theta + kPi}, b_back{b.x, b.y, b.theta + kPi};
    for (const double dubins : dubins_csc_lengths(a, b, r)) ASSERT_LE(rs, dubins + 1e-9) << i;
    for (const double dubins : dubins_csc_lengths(a_back, b_back, r)) ASSERT_LE(rs, dubins + 1e-9) << i;
  }
}

#ifdef EUGENE_WITH_OMPL
// OMPL 1.5.2's Reeds–Shepp as the reference. Where it disagrees, the shorter
// path that reaches the goal is right: ours always reaches it (checked
// above); OMPL's is integrated here with the same closed-form segments.
TEST(ReedsShepp, LengthsMatchOmpl) {
  namespace ob = ompl::base;
  core::Rng rng(14);
  int agree = 0, ompl_longer = 0, ompl_misses_goal = 0;
  double ompl_asymmetry = 0.0;
  for (const double r : {1.0, 0.7}) {
    ob::ReedsSheppStateSpace space(r);
    ob::State* sa = space.allocState();
    ob::State* sb = space.allocState();
    for (int i = 0; i < 10000; ++i) {
      const Pose2 a = random_pose(rng, 5.0), b = random_pose(rng, 5.0);
      sa->as<ob::SE2StateSpace::StateType>()->setXY(a.x, a.y);
      sa->as<ob::SE2StateSpace::StateType>()->setYaw(a.theta);
      sb->as<ob::SE2StateSpace::StateType>()->setXY(b.x, b.y);
      sb->as<ob::SE2StateSpace::StateType>()->setYaw(b.theta);
      const double theirs = space.distance(sa, sb);
      ompl_asymmetry = std::max(ompl_asymmetry, std::abs(theirs - space.distance(sb, sa)));
      const double ours = shortest(a, b, r).length();
      ASSERT_LE(ours, theirs + 1e-6) << "ours is longer at pair " << i;
      if (theirs - ours <= 1e-6) {
        ++agree;
        continue;
      }
      const auto ompl_path = space.reedsShepp(sa, sb);
      Pose2 end = a;
      for (int k = 0; k < 5; ++k) {
        const auto type = ompl_path.type_[k];
        if (type == ob::ReedsSheppStateSpace::RS_NOP) continue;
        const SteerType steer = type == ob::ReedsSheppStateSpace::RS_LEFT    ? SteerType::kLeft
                                : type == ob::ReedsSheppStateSpace::RS_RIGHT ? SteerType::kRight
                                                                             : SteerType::kStraight;
        end = drive(end, {steer, ompl_path.length_[k] * r}, r);
      }
      ++(same_pose(end, b, 1e-6) ? ompl_longer : ompl_misses_goal);
    }
    space.freeState(sa);
    space.freeState(sb);
  }
  std::cout << "Reeds-Shepp vs OMPL 1.5.2 on 20000 pairs: " << agree << " agree within 1e-6, " << ompl_longer
            << " OMPL longer (its path valid but not shortest), " << ompl_misses_goal
            << " OMPL shorter-looking but its path misses the goal; OMPL's largest |d(a,b) - d(b,a)| "
            << ompl_asymmetry << "\n";
  EXPECT_EQ(ompl_misses_goal + ompl_longer + agree, 20000);
}
#endif

#ifdef EUGENE_WITH_OMPL
// Goals on a grid of positions and headings hit the boundary cases of the
// formulas (zero-length segments, centres exactly 2 or 4 radii apart) that
// random pairs almost never do.
TEST(ReedsShepp, GridGoalsMatchOmplBothWays) {
  namespace ob = ompl::base;
  ob::ReedsSheppStateSpace space(1.0);
  ob::State* sa = space.allocState();
  ob::State* sb = space.allocState();
  int pairs = 0, agree = 0, ompl_asymmetric = 0, ompl_longer = 0;
  double worst = 0.0;
  for (int ix = -8; ix <= 8; ++ix) {
    for (int iy = -8; iy <= 8; ++iy) {
      for (int ih = -7; ih <= 8; ++ih) {
        const Pose2 a{0, 0, 0}, b{0.5 * ix, 0.5 * iy, ih * kPi / 8};
        sa->as<ob::SE2StateSpace::StateType>()->setXY(a.x, a.y);
        sa->as<ob::SE2StateSpace::StateType>()->setYaw(a.theta);
        sb->as<ob::SE2StateSpace::StateType>()->setXY(b.x, b.y);
        sb->as<ob::SE2StateSpace::StateType>()->setYaw(b.theta);
        const ReedsSheppPath path = shortest(a, b, 1.0);
        ASSERT_TRUE(same_pose(path.end(), b, kExact)) << path.word();
        const double ours = path.length();
        const double forth = space.distance(sa, sb), back = space.distance(sb, sa);
        ++pairs;
        if (std::abs(forth - back) > 1e-6) ++ompl_asymmetric;
        const double theirs = std::min(forth, back);
        ASSERT_LE(ours, theirs + 1e-6) << b.x << " " << b.y << " " << b.theta;
        if (std::max(forth, back) - ours > 1e-6)
          ++ompl_longer;
        else
          ++agree;
        worst = std::max(worst, std::max(forth, back) - ours);
      }
    }
  }
  space.freeState(sa);
  space.freeState(sb);
  std::cout << "Reeds-Shepp grid vs OMPL 1.5.2: " << pairs << " goals, " << agree << " agree both ways, "
            << ompl_asymmetric << " OMPL a->b != b->a, " << ompl_longer << " OMPL longer one way (worst by "
            << worst << ")\n";
}
#endif

}  // namespace
}  // namespace eugene::planning
