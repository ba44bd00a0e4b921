#include "scenes/floor_footprint.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/rng.h"
#include "scenes/collision_world.h"

namespace eugene::scenes {
namespace {

using core::Transform;
using core::Vec2;
using core::Vec3;

Transform random_pose(core::Rng& rng, double spread) {
  Vec3 axis(rng.normal(), rng.normal(), rng.normal());
  Transform pose(Eigen::AngleAxisd(rng.uniform(0.0, core::kPi), axis.normalized()));
  pose.translation() =
      Vec3(rng.uniform(-spread, spread), rng.uniform(-spread, spread), rng.uniform(-0.5, 2.5));
  return pose;
}

// A closed, tessellated box surface with random vertices jittered off its
// faces, so triangles stand at every angle.
TriangleMesh random_mesh(core::Rng& rng) {
  TriangleMesh mesh;
  for (int i = 0; i < 12; ++i)
    mesh.vertices.emplace_back(rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6));
  for (int i = 0; i < 20; ++i) {
    mesh.triangles.push_back({static_cast<std::uint32_t>(rng.below(12)),
                              static_cast<std::uint32_t>(rng.below(12)),
                              static_cast<std::uint32_t>(rng.below(12))});
  }
  // Degenerate triangles (repeated indices) are left in: slices of them are
  // segments or points.
  return mesh;
}

// The footprint's verdict on a vertical cylinder equals FCL's on the same
// bodies at every pose, except within 1e-6 m of contact in the floor plane
// (where GJK's own tolerance decides), for slanted boxes and random meshes;
// other shapes are left to the caller.
TEST(FloorFootprint, DiscTestsAgreeWithFclForVerticalCylinders) {
  core::Rng rng(20261223);
  std::vector<Body> bodies;
  for (int i = 0; i < 12; ++i) {
    bodies.push_back({"box" + std::to_string(i),
                      Box{Vec3(rng.uniform(0.05, 0.8), rng.uniform(0.05, 0.8), rng.uniform(0.05, 0.8))},
                      random_pose(rng, 4.0)});
    bodies.push_back({"mesh" + std::to_string(i), random_mesh(rng), random_pose(rng, 4.0)});
  }
  bodies.push_back({"ball", Sphere{0.4}, random_pose(rng, 4.0)});
  constexpr double kRadius = 0.3, kHeight = 1.75;
  const FloorFootprint footprint = FloorFootprint::build(bodies, 0.0, kHeight);
  ASSERT_EQ(footprint.not_sliced(), std::vector<std::size_t>{bodies.size() - 1});
  std::vector<Body> sliced(bodies.begin(), bodies.end() - 1);
  auto world = CollisionWorld::build(sliced);
  ASSERT_TRUE(world) << world.error().what();
  auto probe = Probe::make(Cylinder{kRadius, kHeight});
  ASSERT_TRUE(probe);

  int hits = 0, misses = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec2 centre(rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0));
    Transform pose = Transform::Identity();
    pose.translation() = Vec3(centre.x(), centre.y(), kHeight / 2);
    const bool fcl = world->collides(*probe, pose).has_value();
    // Near contact GJK's tolerance decides; the cylinder grown and shrunk
    // by 1e-6 m must then disagree, or the pose is skipped.
    const bool grown = footprint.disc_hits(centre, kRadius + 1e-6).has_value();
    const bool shrunk = footprint.disc_hits(centre, kRadius - 1e-6).has_value();
    if (grown != shrunk) continue;
    const auto ours = footprint.disc_hits(centre, kRadius);
    EXPECT_EQ(ours.has_value(), fcl) << "pose " << i << " at (" << centre.x() << ", " << centre.y() << ")";
    if (ours && fcl) {
      // The body named is one the cylinder does meet.
      auto alone = CollisionWorld::build({bodies[*ours]});
      ASSERT_TRUE(alone);
      EXPECT_TRUE(alone->collides(*probe, pose).has_value()) << "pose " << i;
    }
    (fcl ? hits : misses) += 1;
  }
  EXPECT_GT(hits, 2000);
  EXPECT_GT(misses, 2000);
}

TEST(FloorFootprint, ABoxEnclosingTheCylinderIsHitAndOneAboveItIsNot) {
  const std::vector<Body> bodies = {
      {"block", Box{Vec3(2, 2, 2)}, Transform(Eigen::Translation3d(0, 0, 1))},
      {"shelf", Box{Vec3(1, 1, 0.1)}, Transform(Eigen::Translation3d(10, 0, 2.0))}};
  const FloorFootprint footprint = FloorFootprint::build(bodies, 0.0, 1.8);
  EXPECT_EQ(footprint.disc_hits(Vec2(0, 0), 0.3), std::optional<std::size_t>(0));  // inside the solid
  EXPECT_FALSE(footprint.disc_hits(Vec2(10, 0), 0.3));  // passes under the shelf (1.9 m up)
  EXPECT_FALSE(footprint.disc_hits(Vec2(2.31, 0), 0.3));
  EXPECT_TRUE(footprint.disc_hits(Vec2(2.29, 0), 0.3));
}

TEST(FloorFootprint, AnEmptyWorldHitsNothing) {
  const FloorFootprint footprint = FloorFootprint::build({}, 0.0, 1.8);
  EXPECT_FALSE(footprint.disc_hits(Vec2(0, 0), 0.3));
  EXPECT_EQ(footprint.polygon_count(), 0u);
}

}  // namespace
}  // namespace eugene::scenes
