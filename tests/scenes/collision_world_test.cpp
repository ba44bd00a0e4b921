// Properties of the collision world against analytic geometry: inside, outside
// and touching; meshes agreeing with the primitives they tessellate; distances
// against closed forms; names of the bodies hit; the same answers from many
// threads as from one.

#include "scenes/collision_world.h"

#include <cmath>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/rng.h"

namespace eugene::scenes {
namespace {

using core::Transform;
using core::Vec3;

constexpr double kGap = 1e-4;          // [m] well above FCL's 1e-6 tolerance
constexpr double kDistanceTol = 1e-6;  // [m] FCL's GJK distance tolerance
const Cylinder kActor{0.3, 1.8};       // the reduced model of a walking actor

Transform at(double x, double y, double z) {
  Transform pose = Transform::Identity();
  pose.translation() = Vec3(x, y, z);
  return pose;
}

// The 12 triangles of the box [-h, h] (outward winding is irrelevant to FCL).
TriangleMesh cube_mesh(const Vec3& h) {
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i)
    mesh.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  mesh.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return mesh;
}

CollisionWorld world_of(std::vector<Body> bodies) {
  auto world = CollisionWorld::build(std::move(bodies));
  EXPECT_TRUE(world.has_value()) << (world ? "" : world.error().what());
  return std::move(*world);
}

Probe probe_of(const Shape& shape) {
  auto probe = Probe::make(shape);
  EXPECT_TRUE(probe.has_value());
  return std::move(*probe);
}

// Distance from a point to the box [-h, h], 0 inside.
double point_box_distance(const Vec3& p, const Vec3& h) { return (p.cwiseAbs() - h).cwiseMax(0.0).norm(); }

// A unit box centred at (2, 0, 0.5): its -X face is at x = 1.5.
const Vec3 kHalf(0.5, 0.5, 0.5);

class BoxOrMesh : public ::testing::TestWithParam<bool> {
 protected:
  CollisionWorld world_ =
      world_of({Body{"crate", GetParam() ? Shape(cube_mesh(kHalf)) : Shape(Box{kHalf}), at(2.0, 0.0, 0.5)}});
  Probe actor_ = probe_of(kActor);
};

TEST_P(BoxOrMesh, CylinderOutsideIsFreeAtTheAnalyticDistance) {
  const Clearance clearance = world_.distance(actor_, at(0.0, 0.0, 0.9));
  EXPECT_FALSE(world_.collides(actor_, at(0.0, 0.0, 0.9)));
  EXPECT_NEAR(clearance.distance, 1.5 - 0.3, kDistanceTol);
  EXPECT_EQ(clearance.nearest_body, "crate");
}

TEST_P(BoxOrMesh, CylinderJustApartOrJustOverlappingTheFace) {
  const double touching_x = 1.5 - 0.3;
  EXPECT_FALSE(world_.collides(actor_, at(touching_x - kGap, 0.0, 0.9)));
  EXPECT_NEAR(world_.distance(actor_, at(touching_x - kGap, 0.0, 0.9)).distance, kGap, kDistanceTol);
  const auto hit = world_.collides(actor_, at(touching_x + kGap, 0.0, 0.9));
  ASSERT_TRUE(hit);
  EXPECT_EQ(*hit, "crate");
  EXPECT_EQ(world_.distance(actor_, at(touching_x + kGap, 0.0, 0.9)).distance, 0.0);
}

TEST_P(BoxOrMesh, CylinderAboveTheTopFace) {
  // The cylinder's bottom at z = 1 + gap clears the top face at z = 1.
  EXPECT_FALSE(world_.collides(actor_, at(2.0, 0.0, 1.9 + kGap)));
  EXPECT_TRUE(world_.collides(actor_, at(2.0, 0.0, 1.9 - kGap)));
  EXPECT_NEAR(world_.distance(actor_, at(2.0, 0.0, 1.9 + 0.25)).distance, 0.25, kDistanceTol);
}

TEST_P(BoxOrMesh, SphereDistanceMatchesPointToBoxMinusRadius) {
  const double radius = 0.25;
  Probe ball = probe_of(Sphere{radius});
  core::Rng rng = core::Rng::stream(7, "sphere-box");
  int checked = 0;
  while (checked < 200) {
    const Vec3 p(rng.uniform(0.0, 4.0), rng.uniform(-2.0, 2.0), rng.uniform(-1.5, 2.5));
    const double expected = point_box_distance(p - Vec3(2.0, 0.0, 0.5), kHalf) - radius;
    if (expected < 10 * kGap) continue;  // the analytic form holds outside only
    const Clearance clearance = world_.distance(ball, at(p.x(), p.y(), p.z()));
    ASSERT_NEAR(clearance.distance, expected, kDistanceTol) << p.transpose();
    EXPECT_FALSE(world_.collides(ball, at(p.x(), p.y(), p.z())));
    ++checked;
  }
}

INSTANTIATE_TEST_SUITE_P(Primitive, BoxOrMesh, ::testing::Values(false));
INSTANTIATE_TEST_SUITE_P(TwelveTriangles, BoxOrMesh, ::testing::Values(true));

TEST(CollisionWorld, CylinderInsideABoxCollidesButInsideAClosedMeshDoesNot) {
  // A mesh is a surface (shapes.h): only the solid box reports a probe fully inside.
  const Vec3 big(2.0, 2.0, 2.0);
  CollisionWorld solid = world_of({Body{"solid", Box{big}, at(0, 0, 2)}});
  CollisionWorld hollow = world_of({Body{"hollow", cube_mesh(big), at(0, 0, 2)}});
  Probe actor = probe_of(kActor);
  EXPECT_TRUE(solid.collides(actor, at(0, 0, 2)));
  EXPECT_FALSE(hollow.collides(actor, at(0, 0, 2)));
  EXPECT_NEAR(hollow.distance(actor, at(0, 0, 2)).distance, 2.0 - 0.9, kDistanceTol);
}

TEST(CollisionWorld, CylinderSphereDistancesMatchClosedForms) {
  Probe actor = probe_of(kActor);
  const double r = 0.2;
  struct Case {
    Vec3 centre;
    double expected;
  };
  const std::vector<Case> cases = {
      {{1.0, 0.0, 0.0}, 1.0 - 0.3 - r},                                             // beside the side
      {{0.0, 0.0, 2.0}, 2.0 - 0.9 - r},                                             // above the top
      {{1.0, 0.0, 1.5}, std::hypot(1.0 - 0.3, 1.5 - 0.9) - r},                      // off the rim
      {{-0.6, 0.8, -1.4}, std::hypot(std::hypot(-0.6, 0.8) - 0.3, 1.4 - 0.9) - r},  // off the bottom rim
  };
  for (const Case& c : cases) {
    CollisionWorld world = world_of({Body{"ball", Sphere{r}, at(c.centre.x(), c.centre.y(), c.centre.z())}});
    EXPECT_NEAR(world.distance(actor, Transform::Identity()).distance, c.expected, kDistanceTol)
        << c.centre.transpose();
  }
}

TEST(CollisionWorld, ReportsTheBodyThatIsHitAndTheNearest) {
  CollisionWorld world = world_of({
      Body{"table", Box{Vec3(0.6, 0.4, 0.375)}, at(0.0, 0.0, 0.375)},
      Body{"wall", Box{Vec3(0.05, 3.0, 1.25)}, at(3.0, 0.0, 1.25)},
      Body{"lamp", Cylinder{0.15, 1.6}, at(-2.0, 2.0, 0.8)},
  });
  Probe actor = probe_of(kActor);
  EXPECT_EQ(world.collides(actor, at(2.8, 0.0, 0.9)).value_or("none"), "wall");
  EXPECT_EQ(world.collides(actor, at(0.8, 0.2, 0.9)).value_or("none"), "table");
  EXPECT_EQ(world.collides(actor, at(-2.2, 2.1, 0.9)).value_or("none"), "lamp");
  EXPECT_FALSE(world.collides(actor, at(1.5, -1.5, 0.9)));
  const Clearance near_wall = world.distance(actor, at(2.0, -1.0, 0.9));
  EXPECT_EQ(near_wall.nearest_body, "wall");
  EXPECT_NEAR(near_wall.distance, 3.0 - 0.05 - 0.3 - 2.0, kDistanceTol);
}

TEST(CollisionWorld, ClearByAgreesWithDistance) {
  CollisionWorld world = world_of({
      Body{"crate", Box{kHalf}, at(2.0, 0.0, 0.5)},
      Body{"shelf", cube_mesh(Vec3(0.2, 1.0, 1.0)), at(-1.5, 0.5, 1.0)},
  });
  Probe actor = probe_of(kActor);
  core::Rng rng = core::Rng::stream(11, "clear-by");
  for (int i = 0; i < 200; ++i) {
    const Transform pose = at(rng.uniform(-3.0, 4.0), rng.uniform(-2.0, 2.0), 0.9);
    const double d = world.distance(actor, pose).distance;
    for (double margin : {0.0, 0.05, 0.3, 1.0}) {
      if (std::abs(d - margin) < 10 * kDistanceTol) continue;  // undecidable within FCL's tolerance
      EXPECT_EQ(world.clear_by(actor, pose, margin), d >= margin) << "d " << d << " margin " << margin;
    }
  }
}

TEST(CollisionWorld, RotatedBoxDistanceUsesItsLocalFrame) {
  Transform pose = at(1.0, 1.0, 0.5);
  pose.linear() = core::Quat(Eigen::AngleAxisd(0.7, Vec3::UnitZ())).toRotationMatrix();
  CollisionWorld world = world_of({Body{"turned", Box{kHalf}, pose}});
  Probe ball = probe_of(Sphere{0.1});
  const Vec3 p(2.5, 0.2, 0.7);
  const double expected = point_box_distance(pose.inverse() * p, kHalf) - 0.1;
  EXPECT_NEAR(world.distance(ball, at(p.x(), p.y(), p.z())).distance, expected, kDistanceTol);
}

TEST(CollisionWorld, EmptyWorldIsClearEverywhere) {
  CollisionWorld world = world_of({});
  Probe actor = probe_of(kActor);
  EXPECT_FALSE(world.collides(actor, at(0, 0, 0.9)));
  EXPECT_TRUE(std::isinf(world.distance(actor, at(0, 0, 0.9)).distance));
  EXPECT_TRUE(world.clear_by(actor, at(0, 0, 0.9), 100.0));
}

TEST(CollisionWorld, ShapeConveniencesAgreeWithProbes) {
  CollisionWorld world = world_of({Body{"crate", Box{kHalf}, at(2.0, 0.0, 0.5)}});
  Probe actor = probe_of(kActor);
  for (double x : {0.0, 1.0, 1.25, 2.0}) {
    const auto by_shape = world.collides(kActor, at(x, 0, 0.9));
    ASSERT_TRUE(by_shape.has_value());
    EXPECT_EQ(by_shape->has_value(), world.collides(actor, at(x, 0, 0.9)).has_value());
    EXPECT_EQ(world.distance(kActor, at(x, 0, 0.9))->distance, world.distance(actor, at(x, 0, 0.9)).distance);
  }
  const auto bad = world.collides(Cylinder{-1.0, 1.0}, at(0, 0, 0));
  ASSERT_FALSE(bad.has_value());
  EXPECT_EQ(bad.error().code, core::ErrorCode::kBadInput);
}

TEST(CollisionWorld, BuildRefusesUnusableBodies) {
  const auto duplicate = CollisionWorld::build({Body{"a", Sphere{1.0}}, Body{"a", Sphere{1.0}}});
  ASSERT_FALSE(duplicate);
  EXPECT_NE(duplicate.error().message.find("'a' appears more than once"), std::string::npos);

  TriangleMesh broken = cube_mesh(kHalf);
  broken.triangles.push_back({0, 1, 8});
  const auto bad_index = CollisionWorld::build({Body{"broken", broken}});
  ASSERT_FALSE(bad_index);
  EXPECT_EQ(bad_index.error().code, core::ErrorCode::kBadInput);
  EXPECT_NE(bad_index.error().message.find("broken"), std::string::npos);

  Transform scaled = Transform::Identity();
  scaled.linear() *= 2.0;
  EXPECT_FALSE(CollisionWorld::build({Body{"scaled", Sphere{1.0}, scaled}}));
  EXPECT_FALSE(CollisionWorld::build({Body{"flat", Box{Vec3(1.0, 0.0, 1.0)}}}));
  EXPECT_FALSE(CollisionWorld::build({Body{"nan", Sphere{std::nan("")}}}));
}

TEST(CollisionPair, TwoActorsAtAnalyticDistances) {
  Probe a = probe_of(kActor);
  Probe b = probe_of(kActor);
  EXPECT_NEAR(distance(a, at(0, 0, 0.9), b, at(1.0, 0, 0.9)), 1.0 - 0.6, kDistanceTol);
  EXPECT_FALSE(collide(a, at(0, 0, 0.9), b, at(0.6 + kGap, 0, 0.9)));
  EXPECT_TRUE(collide(a, at(0, 0, 0.9), b, at(0.6 - kGap, 0, 0.9)));
  EXPECT_EQ(distance(a, at(0, 0, 0.9), b, at(0.3, 0, 0.9)), 0.0);
  Probe tray = probe_of(cube_mesh(Vec3(0.3, 0.2, 0.02)));
  EXPECT_TRUE(collide(a, at(0, 0, 0.9), tray, at(0.4, 0, 1.0)));
  EXPECT_NEAR(distance(a, at(0, 0, 0.9), tray, at(1.0, 0, 1.0)), 1.0 - 0.3 - 0.3, kDistanceTol);
}

// A cluttered room: boxes, cylinders, capsules and tessellated crates.
std::vector<Body> clutter() {
  std::vector<Body> bodies;
  core::Rng rng = core::Rng::stream(3, "clutter");
  for (int i = 0; i < 40; ++i) {
    const Transform pose = at(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(0.2, 1.0));
    const std::string name = "thing" + std::to_string(i);
    switch (i % 4) {
      case 0:
        bodies.push_back({name, Box{Vec3(rng.uniform(0.1, 0.6), rng.uniform(0.1, 0.6), 0.4)}, pose});
        break;
      case 1:
        bodies.push_back({name, Cylinder{rng.uniform(0.1, 0.4), 0.8}, pose});
        break;
      case 2:
        bodies.push_back({name, Capsule{rng.uniform(0.1, 0.3), 0.5}, pose});
        break;
      default:
        bodies.push_back({name, cube_mesh(Vec3(0.3, rng.uniform(0.2, 0.7), 0.4)), pose});
        break;
    }
  }
  return bodies;
}

struct Answer {
  std::string hit;
  double distance;
  std::string nearest;
  bool operator==(const Answer&) const = default;
};

std::vector<Answer> answers(const CollisionWorld& world, const std::vector<Transform>& poses) {
  Probe actor = probe_of(kActor);
  std::vector<Answer> out;
  for (const Transform& pose : poses) {
    const Clearance clearance = world.distance(actor, pose);
    out.push_back({std::string(world.collides(actor, pose).value_or("")), clearance.distance,
                   std::string(clearance.nearest_body)});
  }
  return out;
}

TEST(CollisionWorld, ConcurrentQueriesGiveTheSingleThreadedAnswers) {
  const CollisionWorld world = world_of(clutter());
  std::vector<Transform> poses;
  core::Rng rng = core::Rng::stream(5, "poses");
  for (int i = 0; i < 1500; ++i) poses.push_back(at(rng.uniform(-6, 6), rng.uniform(-6, 6), 0.9));
  const std::vector<Answer> expected = answers(world, poses);
  int hits = 0;
  for (const Answer& a : expected) hits += a.hit.empty() ? 0 : 1;
  ASSERT_GT(hits, 50);  // the poses exercise both outcomes
  ASSERT_LT(hits, 1450);

  constexpr int kThreads = 4;
  std::vector<std::vector<Answer>> got(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) threads.emplace_back([&, t] { got[t] = answers(world, poses); });
  for (std::thread& thread : threads) thread.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_TRUE(got[t] == expected) << "thread " << t;
}

// The distance between two segments, which turns two capsules' radii into
// an overlap: crossing at right angles, parallel side by side, end to end
// on one line, and one through the other.
TEST(SegmentDistance, IsTheClosestApproachOfTheTwoAxes) {
  const core::Vec3 o = core::Vec3::Zero();
  EXPECT_NEAR(segment_distance(core::Vec3(-1, 0, 0), core::Vec3(1, 0, 0), core::Vec3(0, -1, 0.3),
                               core::Vec3(0, 1, 0.3)),
              0.3, 1e-12);
  EXPECT_NEAR(segment_distance(o, core::Vec3(0, 0, 1), core::Vec3(0.2, 0, 0.5), core::Vec3(0.2, 0, 3)), 0.2,
              1e-12);
  EXPECT_NEAR(segment_distance(o, core::Vec3(1, 0, 0), core::Vec3(1.5, 0, 0), core::Vec3(2, 0, 0)), 0.5,
              1e-12);
  EXPECT_NEAR(
      segment_distance(core::Vec3(-1, 0, 0), core::Vec3(1, 0, 0), core::Vec3(0, 0, -1), core::Vec3(0, 0, 1)),
      0.0, 1e-12);
}

}  // namespace
}  // namespace eugene::scenes
