#include "locomotion/velocity_space.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/rng.h"

namespace eugene::locomotion {
namespace {

// A walking library as gait analysis produces it: speeds 0.5–1.5 m/s, turn
// rates ±1 rad/s, jittered, with mirrored cycles (ω → −ω) on odd ids.
std::vector<VelocityPoint> library_points(std::uint64_t seed) {
  core::Rng rng(seed);
  std::vector<VelocityPoint> points;
  for (int i = 0; i < 20; ++i) {
    const double v = rng.uniform(0.5, 1.5);
    const double omega = rng.uniform(0.0, 1.0);
    points.push_back({2 * i, v, omega, "clip#" + std::to_string(i)});
    points.push_back({2 * i + 1, v, -omega, "clip#" + std::to_string(i) + " (mirrored)"});
  }
  return points;
}

// Dyadic grid v ∈ {0.5, 1, 1.5}, ω ∈ {-1, -0.5, 0, 0.5, 1}: edge midpoints are
// exact, and its squares are cocircular, the case where Delaunay is ambiguous.
std::vector<VelocityPoint> grid_points() {
  std::vector<VelocityPoint> points;
  int id = 0;
  for (double v : {0.5, 1.0, 1.5})
    for (double omega : {-1.0, -0.5, 0.0, 0.5, 1.0}) points.push_back({id++, v, omega, ""});
  return points;
}

const VelocityPoint& point_with_id(const VelocitySpace& space, int id) {
  return *std::find_if(space.points().begin(), space.points().end(),
                       [id](const VelocityPoint& p) { return p.id == id; });
}

core::Vec2 reproduce(const VelocitySpace& space, const VelocityQuery& q) {
  core::Vec2 sum = core::Vec2::Zero();
  for (int k = 0; k < 3; ++k) {
    const VelocityPoint& p = point_with_id(space, q.ids[k]);
    sum += q.weights[k] * core::Vec2(p.v, p.omega);
  }
  return sum;
}

void expect_valid_weights(const VelocitySpace& space, const VelocityQuery& q) {
  double sum = 0.0;
  for (double w : q.weights) {
    EXPECT_GE(w, 0.0);
    sum += w;
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_TRUE(std::is_sorted(q.ids.begin(), q.ids.end()));
  std::array<int, 3> ids = q.ids;
  EXPECT_TRUE(std::binary_search(space.triangles().begin(), space.triangles().end(), ids))
      << "ids are not a Delaunay triangle";
  EXPECT_LT((reproduce(space, q) - q.blended).norm(), 1e-9);
}

// Brute force over the hull's edges: the smallest scaled distance from q to
// any of them, each edge by its own closed-form point-segment distance.
double boundary_distance(const VelocityHull& hull, const core::Vec2& q) {
  const core::Vec2 s(1.0, hull.omega_scale());
  const core::Vec2 qs = q.cwiseProduct(s);
  double best = std::numeric_limits<double>::infinity();
  const auto& h = hull.vertices();
  for (std::size_t i = 0; i < h.size(); ++i) {
    const core::Vec2 a = h[i].cwiseProduct(s), e = h[(i + 1) % h.size()].cwiseProduct(s) - a;
    const double t = std::clamp((qs - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * e - qs).norm());
  }
  return best;
}

TEST(VelocitySpace, RandomInsideQueriesGetWeightsThatReproduceThem) {
  const auto space = VelocitySpace::build(library_points(7));
  ASSERT_TRUE(space) << space.error().message;
  core::Rng rng(11);
  int inside = 0;
  for (int i = 0; i < 2000; ++i) {
    const double v = rng.uniform(0.4, 1.6), omega = rng.uniform(-1.1, 1.1);
    const auto q = space->query(v, omega);
    ASSERT_TRUE(q);
    if (space->hull().contains(v, omega, -1e-9)) {
      ++inside;
      EXPECT_TRUE(q->inside);
      EXPECT_EQ(q->distance, 0.0);
      EXPECT_EQ(q->play_rate, 1.0);
      EXPECT_EQ(q->blended, core::Vec2(v, omega));
      expect_valid_weights(*space, *q);
    } else if (!space->hull().contains(v, omega, 1e-9)) {
      EXPECT_FALSE(q->inside);
    }
  }
  EXPECT_GT(inside, 500);
}

TEST(VelocitySpace, QueryAtACycleGivesThatCycleWeightOne) {
  const auto space = VelocitySpace::build(library_points(3));
  ASSERT_TRUE(space);
  for (const VelocityPoint& p : space->points()) {
    const auto q = space->query(p.v, p.omega);
    ASSERT_TRUE(q);
    EXPECT_EQ(q->location, Location::kVertex);
    expect_valid_weights(*space, *q);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(q->weights[k], q->ids[k] == p.id ? 1.0 : 0.0);
  }
}

TEST(VelocitySpace, QueryOnAnEdgeWeighsOnlyItsTwoEnds) {
  const auto space = VelocitySpace::build(grid_points());
  ASSERT_TRUE(space);
  ASSERT_FALSE(space->edges().empty());
  for (const auto& [a, b] : space->edges()) {
    const VelocityPoint &pa = point_with_id(*space, a), &pb = point_with_id(*space, b);
    const auto q = space->query(0.5 * (pa.v + pb.v), 0.5 * (pa.omega + pb.omega));
    ASSERT_TRUE(q);
    EXPECT_EQ(q->location, Location::kEdge);
    EXPECT_TRUE(q->inside);
    expect_valid_weights(*space, *q);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(q->weights[k], q->ids[k] == a || q->ids[k] == b ? 0.5 : 0.0, 1e-15);
  }
}

TEST(VelocitySpace, OutsideQueriesProjectToTheClosestHullPoint) {
  for (double omega_scale : {1.0, 0.4, 2.5}) {
    VelocitySpaceSettings settings;
    settings.omega_scale = omega_scale;
    const auto space = VelocitySpace::build(library_points(5), settings);
    ASSERT_TRUE(space);
    const VelocityHull& hull = space->hull();
    core::Rng rng(17);
    int outside = 0;
    for (int i = 0; i < 300; ++i) {
      const core::Vec2 q(rng.uniform(-0.5, 2.5), rng.uniform(-2.5, 2.5));
      if (hull.contains(q.x(), q.y(), 1e-9)) continue;
      ++outside;
      const auto r = space->query(q.x(), q.y());
      ASSERT_TRUE(r);
      EXPECT_FALSE(r->inside);
      expect_valid_weights(*space, *r);
      EXPECT_NE(r->location, Location::kFace);
      // On the boundary: inside within rounding, and at distance 0 from an edge.
      EXPECT_TRUE(hull.contains(r->blended.x(), r->blended.y(), 1e-9));
      EXPECT_LT(boundary_distance(hull, r->blended), 1e-12);
      const core::Vec2 d = (r->blended - q).cwiseProduct(core::Vec2(1.0, omega_scale));
      EXPECT_NEAR(r->distance, d.norm(), 1e-12);
      EXPECT_NEAR(r->distance, boundary_distance(hull, q), 1e-12);
      EXPECT_EQ(hull.project(q.x(), q.y()).point, r->blended);
    }
    EXPECT_GT(outside, 100);
  }
}

TEST(VelocitySpace, PlayRateCoversTheSpeedLeftWithinItsBounds) {
  const auto space = VelocitySpace::build(grid_points());
  ASSERT_TRUE(space);
  const auto slightly_fast = space->query(1.6, 0.25);
  ASSERT_TRUE(slightly_fast);
  EXPECT_EQ(slightly_fast->blended, core::Vec2(1.5, 0.25));
  EXPECT_NEAR(slightly_fast->play_rate, 1.6 / 1.5, 1e-15);
  EXPECT_FALSE(slightly_fast->play_rate_clamped);
  EXPECT_NEAR(slightly_fast->speed_residual, 0.0, 1e-15);

  const auto too_fast = space->query(2.5, 0.0);
  ASSERT_TRUE(too_fast);
  EXPECT_EQ(too_fast->play_rate, 1.25);
  EXPECT_TRUE(too_fast->play_rate_clamped);
  EXPECT_NEAR(too_fast->speed_residual, 2.5 - 1.25 * 1.5, 1e-15);

  const auto too_slow = space->query(0.3, -0.5);
  ASSERT_TRUE(too_slow);
  EXPECT_EQ(too_slow->play_rate, 0.75);
  EXPECT_TRUE(too_slow->play_rate_clamped);
  EXPECT_NEAR(too_slow->speed_residual, 0.3 - 0.75 * 0.5, 1e-15);

  // Outside in ω only: the speed matches, nothing to cover.
  const auto sharp_turn = space->query(1.0, 1.4);
  ASSERT_TRUE(sharp_turn);
  EXPECT_FALSE(sharp_turn->inside);
  EXPECT_EQ(sharp_turn->play_rate, 1.0);
  EXPECT_FALSE(sharp_turn->play_rate_clamped);
}

TEST(VelocitySpace, StandingCyclesCannotBeSpedUp) {
  const auto space = VelocitySpace::build({{0, 0.0, -0.5, "turn on the spot right"},
                                           {1, 0.0, 0.5, "turn on the spot left"},
                                           {2, 1.0, 0.0, "walk"}});
  ASSERT_TRUE(space);
  const auto backwards = space->query(-0.5, 0.0);
  ASSERT_TRUE(backwards);
  EXPECT_EQ(backwards->blended, core::Vec2(0.0, 0.0));
  EXPECT_EQ(backwards->play_rate, 1.0);
  EXPECT_TRUE(backwards->play_rate_clamped);
  EXPECT_EQ(backwards->speed_residual, -0.5);
}

TEST(VelocitySpace, DuplicatesAreMergedIntoTheLowestId) {
  std::vector<VelocityPoint> points = grid_points();  // ids 0..14
  points.push_back({20, 1.0, 0.0, "exact copy of 7"});
  points.push_back({21, 1.0 + 4e-4, 0.5 - 4e-4, "near copy of 8"});
  points.push_back({-1, 0.5, -1.0, "copy of 0 with a lower id"});
  const auto space = VelocitySpace::build(points);
  ASSERT_TRUE(space) << space.error().message;
  ASSERT_EQ(space->merged().size(), 3u);
  EXPECT_EQ(space->merged()[0].merged_id, 0);
  EXPECT_EQ(space->merged()[0].kept_id, -1);
  EXPECT_EQ(space->merged()[1].merged_id, 20);
  EXPECT_EQ(space->merged()[1].kept_id, 7);
  EXPECT_EQ(space->merged()[2].merged_id, 21);
  EXPECT_EQ(space->merged()[2].kept_id, 8);
  EXPECT_EQ(space->points().size(), 15u);
  const auto q = space->query(1.0, 0.0);
  ASSERT_TRUE(q);
  EXPECT_EQ(q->location, Location::kVertex);
  expect_valid_weights(*space, *q);
}

TEST(VelocitySpace, NearlyCollinearSetsAreRefusedWithAReason) {
  std::vector<VelocityPoint> line;
  for (int i = 0; i < 10; ++i) line.push_back({i, 0.5 + 0.1 * i, 0.2 * (0.5 + 0.1 * i) + 1e-3 * (i % 2), ""});
  const auto refused = VelocitySpace::build(line);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().code, core::ErrorCode::kBadInput);
  EXPECT_NE(refused.error().message.find("collinear"), std::string::npos) << refused.error().message;

  for (auto& p : line) p.omega = 0.3 * p.v;  // exactly collinear
  const auto exact = VelocitySpace::build(line);
  ASSERT_FALSE(exact);
  EXPECT_EQ(exact.error().code, core::ErrorCode::kBadInput);
  EXPECT_NE(exact.error().message.find("collinear"), std::string::npos);

  line.push_back({99, 1.0, 0.3 + 0.02, "one turning cycle off the line"});
  EXPECT_TRUE(VelocitySpace::build(line));
}

TEST(VelocitySpace, ASliverTriangleStillGivesValidWeights) {
  // Cycle 1 sits 1e-7 rad/s above the line 0–2: a sliver, but the set is wide.
  const auto space =
      VelocitySpace::build({{0, 0.5, 0.0, ""}, {1, 1.0, 1e-7, ""}, {2, 1.5, 0.0, ""}, {3, 1.0, 1.0, ""}});
  ASSERT_TRUE(space);
  for (double omega : {0.0, 2e-8, 5e-8, 9e-8, -1e-8}) {
    const auto q = space->query(1.0, omega);
    ASSERT_TRUE(q);
    expect_valid_weights(*space, *q);
  }
}

TEST(VelocitySpace, FewerThanThreeUsableCyclesFail) {
  for (const std::vector<VelocityPoint>& points :
       {std::vector<VelocityPoint>{}, std::vector<VelocityPoint>{{0, 1.0, 0.0, ""}, {1, 1.2, 0.5, ""}},
        std::vector<VelocityPoint>{
            {0, 1.0, 0.0, ""}, {1, 1.2, 0.5, ""}, {2, 1.0, 0.0, ""}, {3, 1.2, 0.5, ""}}}) {
    const auto space = VelocitySpace::build(points);
    ASSERT_FALSE(space);
    EXPECT_EQ(space.error().code, core::ErrorCode::kBadInput);
    EXPECT_NE(space.error().message.find("fewer than three"), std::string::npos) << space.error().message;
  }
}

TEST(VelocitySpace, BadValuesAndRepeatedIdsAreRefused) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto points = grid_points();
  points[3].omega = nan;
  EXPECT_EQ(VelocitySpace::build(points).error().code, core::ErrorCode::kBadInput);
  points = grid_points();
  points[3].id = points[4].id;
  EXPECT_EQ(VelocitySpace::build(points).error().code, core::ErrorCode::kBadInput);
  const auto space = VelocitySpace::build(grid_points());
  ASSERT_TRUE(space);
  EXPECT_EQ(space->query(nan, 0.0).error().code, core::ErrorCode::kBadInput);
}

TEST(VelocitySpace, ResultsDoNotDependOnInsertionOrder) {
  for (const auto& original : {grid_points(), library_points(9)}) {
    std::vector<VelocityPoint> shuffled = original;
    core::Rng rng(23);
    for (std::size_t i = shuffled.size() - 1; i > 0; --i) std::swap(shuffled[i], shuffled[rng.below(i + 1)]);
    std::reverse(shuffled.begin(), shuffled.end());
    const auto a = VelocitySpace::build(original), b = VelocitySpace::build(shuffled);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->triangles(), b->triangles());
    EXPECT_EQ(a->edges(), b->edges());
    EXPECT_EQ(a->hull().vertices(), b->hull().vertices());
    core::Rng queries(29);
    for (int i = 0; i < 500; ++i) {
      const double v = queries.uniform(0.0, 2.0), omega = queries.uniform(-1.5, 1.5);
      const auto qa = a->query(v, omega), qb = b->query(v, omega);
      EXPECT_EQ(qa->ids, qb->ids);
      EXPECT_EQ(qa->weights, qb->weights);  // bit-identical
      EXPECT_EQ(qa->blended, qb->blended);
    }
  }
}

TEST(VelocityHull, IsConvexCounterClockwiseAndHoldsEveryCycle) {
  const auto space = VelocitySpace::build(library_points(13));
  ASSERT_TRUE(space);
  const auto& h = space->hull().vertices();
  ASSERT_GE(h.size(), 3u);
  for (std::size_t i = 0; i < h.size(); ++i) {
    const core::Vec2 e1 = h[(i + 1) % h.size()] - h[i], e2 = h[(i + 2) % h.size()] - h[(i + 1) % h.size()];
    EXPECT_GE(e1.x() * e2.y() - e1.y() * e2.x(), 0.0) << "turns right at vertex " << i + 1;
  }
  for (const VelocityPoint& p : space->points()) EXPECT_TRUE(space->hull().contains(p.v, p.omega));
  for (const core::Vec2& corner : h)
    EXPECT_TRUE(std::any_of(space->points().begin(), space->points().end(),
                            [&](const VelocityPoint& p) { return core::Vec2(p.v, p.omega) == corner; }));
  const Interval speeds = space->hull().speed_range();
  double lo = 1e9, hi = -1e9;
  for (const VelocityPoint& p : space->points()) lo = std::min(lo, p.v), hi = std::max(hi, p.v);
  EXPECT_EQ(speeds.lo, lo);
  EXPECT_EQ(speeds.hi, hi);
}

TEST(VelocityHull, RangesEndOnTheBoundary) {
  const auto space = VelocitySpace::build(library_points(13));
  ASSERT_TRUE(space);
  const VelocityHull& hull = space->hull();
  const Interval speeds = hull.speed_range();
  EXPECT_FALSE(hull.omega_range(speeds.lo - 1e-6));
  EXPECT_FALSE(hull.omega_range(speeds.hi + 1e-6));
  EXPECT_TRUE(hull.omega_range(speeds.lo));
  EXPECT_TRUE(hull.omega_range(speeds.hi));
  for (int i = 1; i < 20; ++i) {
    const double v = speeds.lo + (speeds.hi - speeds.lo) * i / 20.0;
    const auto range = hull.omega_range(v);
    ASSERT_TRUE(range);
    EXPECT_LT(range->lo, range->hi);
    for (double omega : {range->lo, range->hi}) {
      EXPECT_TRUE(hull.contains(v, omega, 1e-12));
      EXPECT_LT(hull.closest_boundary_point(v, omega).distance, 1e-12);
    }
    EXPECT_FALSE(hull.contains(v, range->hi + 1e-6));
    EXPECT_FALSE(hull.contains(v, range->lo - 1e-6));
    // Mirrored library: ω = 0 is inside, and the symmetric limit is the nearer side.
    const auto limit = hull.max_abs_omega(v);
    ASSERT_TRUE(limit);
    EXPECT_EQ(*limit, std::min(-range->lo, range->hi));
  }
  for (double kappa : {0.0, 0.3, -0.6, 1.2}) {
    const auto range = hull.speed_range_for_curvature(kappa);
    ASSERT_TRUE(range) << kappa;
    for (double v : {range->lo, range->hi})
      EXPECT_LT(hull.closest_boundary_point(v, kappa * v).distance, 1e-12);
    EXPECT_FALSE(hull.contains(range->hi + 1e-6, kappa * (range->hi + 1e-6)));
  }
  EXPECT_FALSE(hull.speed_range_for_curvature(1e3));  // tighter than any cycle turns
  EXPECT_EQ(hull.project(1.0, 0.0).edge, -1);
}

}  // namespace
}  // namespace eugene::locomotion
