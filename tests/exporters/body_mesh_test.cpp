#include "exporters/body_mesh.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "mocap/bvh.h"
#include "mocap/roles.h"
#include "tests/support/test_paths.h"

namespace eugene::exporters {
namespace {

namespace fs = std::filesystem;
using core::Transform;
using core::Vec3;

struct Fitted {
  mocap::Skeleton skeleton;
  mocap::JointRoles roles;
  BodyMesh mesh;
};

Fitted fit(const fs::path& bvh) {
  Fitted out;
  auto clip = mocap::read_bvh(bvh);
  EXPECT_TRUE(clip.has_value()) << (clip ? "" : clip.error().what());
  if (!clip) return out;
  out.skeleton = clip->clip.skeleton;
  auto roles = mocap::find_roles(out.skeleton);
  EXPECT_TRUE(roles.has_value()) << (roles ? "" : roles.error().what());
  if (!roles) return out;
  out.roles = *roles;
  auto mesh = fit_body_mesh(out.skeleton, out.roles, choose_bind_pose(clip->clip, out.roles));
  EXPECT_TRUE(mesh.has_value()) << (mesh ? "" : mesh.error().what());
  if (mesh) out.mesh = std::move(*mesh);
  return out;
}

// Vertical extent of the joints from the pelvis down and up in the bind
// pose, End Sites included: head top to the lowest foot joint [m].
double skeleton_height(const mocap::Skeleton& skeleton, int pelvis, const std::vector<Transform>& world) {
  std::vector<bool> in_body(skeleton.size(), false);
  double low = 1e9, high = -1e9;
  for (int j = 0; j < skeleton.size(); ++j) {
    const int parent = skeleton.joints[j].parent;
    in_body[j] = j == pelvis || (parent >= 0 && in_body[parent]);
    if (!in_body[j]) continue;
    std::vector<Vec3> points{world[j].translation()};
    if (skeleton.joints[j].end_site) points.push_back(world[j] * *skeleton.joints[j].end_site);
    for (const Vec3& p : points) {
      low = std::min(low, p.z());
      high = std::max(high, p.z());
    }
  }
  return high - low;
}

// Every property the exporter and renderer rely on. `head_tip` [m] is how far
// the head may reach above the skeleton's top joint (when the file has no
// head End Site the body adds a head of typical size).
void check_body(const Fitted& f, const std::string& label, double head_tip = 0.0) {
  SCOPED_TRACE(label);
  const BodyMesh& mesh = f.mesh;
  const auto n = mesh.positions.size();
  ASSERT_GT(n, 0u);
  ASSERT_EQ(mesh.normals.size(), n);
  ASSERT_EQ(mesh.influences.size(), n);
  ASSERT_EQ(mesh.bind_pose.size(), static_cast<std::size_t>(f.skeleton.size()));
  EXPECT_GE(mesh.triangles.size(), 1000u);
  EXPECT_LE(mesh.triangles.size(), 10000u);

  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0.0;
    for (const Influence& influence : mesh.influences[i]) {
      ASSERT_GE(influence.joint, 0);
      ASSERT_LT(influence.joint, f.skeleton.size());
      ASSERT_GE(influence.weight, 0.0);
      ASSERT_LE(influence.weight, 1.0);
      sum += influence.weight;
    }
    ASSERT_NEAR(sum, 1.0, 1e-9) << "vertex " << i;
    ASSERT_NEAR(mesh.normals[i].norm(), 1.0, 1e-9) << "vertex " << i;
  }
  for (const auto& t : mesh.triangles)
    for (std::uint32_t i : t) ASSERT_LT(i, n);

  std::uint32_t covered_vertices = 0, covered_triangles = 0;
  for (const BodyPart& part : mesh.parts) {
    SCOPED_TRACE(part.name);
    EXPECT_EQ(part.first_vertex, covered_vertices);
    EXPECT_EQ(part.first_triangle, covered_triangles);
    covered_vertices += part.vertex_count;
    covered_triangles += part.triangle_count;
    // Closed and consistently wound: every edge once in each direction.
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
    double volume = 0.0;
    for (std::uint32_t t = part.first_triangle; t < part.first_triangle + part.triangle_count; ++t) {
      const auto& tri = mesh.triangles[t];
      for (int k = 0; k < 3; ++k) {
        ASSERT_GE(tri[k], part.first_vertex);
        ASSERT_LT(tri[k], part.first_vertex + part.vertex_count);
        ++edges[{tri[k], tri[(k + 1) % 3]}];
      }
      volume += mesh.positions[tri[0]].dot(mesh.positions[tri[1]].cross(mesh.positions[tri[2]])) / 6.0;
    }
    for (const auto& [edge, count] : edges) {
      ASSERT_EQ(count, 1) << edge.first << "-" << edge.second;
      ASSERT_EQ(edges.count({edge.second, edge.first}), 1u)
          << "open edge " << edge.first << "-" << edge.second;
    }
    EXPECT_GT(volume, 0.0) << "inward winding";
    // Normals point away from the bone's axis (along it at the two apexes).
    const Vec3 axis = (part.end - part.start).normalized();
    for (std::uint32_t i = part.first_vertex; i < part.first_vertex + part.vertex_count; ++i) {
      const Vec3 from_start = mesh.positions[i] - part.start;
      const Vec3 radial = from_start - from_start.dot(axis) * axis;
      const Vec3 away = radial.norm() > 1e-9          ? radial.normalized()
                        : from_start.dot(axis) < 1e-9 ? Vec3(-axis)
                                                      : axis;
      ASSERT_GT(mesh.normals[i].dot(away), 0.0) << "vertex " << i;
    }
  }
  EXPECT_EQ(covered_vertices, n);
  EXPECT_EQ(covered_triangles, mesh.triangles.size());

  double low = 1e9, high = -1e9;
  for (const Vec3& p : mesh.positions) {
    low = std::min(low, p.z());
    high = std::max(high, p.z());
  }
  const double height = skeleton_height(f.skeleton, f.roles.pelvis, mesh.bind_pose);
  EXPECT_GT(high - low, 0.95 * height) << "skeleton " << height << " m";
  EXPECT_LT(high - low, 1.05 * height + head_tip) << "skeleton " << height << " m";
}

TEST(BodyMesh, MannequinIsClosedSkinnedAndAsTallAsTheSkeleton) {
  check_body(fit(testing::source_dir() / "assets" / "mannequin" / "mannequin.bvh"), "mannequin");
}

TEST(BodyMesh, FitsTheBandaiNamcoAndCmuSkeletons) {
  EUGENE_REQUIRE_SHARED();
  // Its head has a zero End Site: the body adds a head of 0.12 statures.
  check_body(fit(testing::shared_dir() / "mocap" / "bandai-namco-2" / "dataset-2_walk_active_001.bvh"),
             "bandai", 0.12 * 1.8);
  for (const char* file : {"35_07.bvh", "69_20.bvh"})
    check_body(fit(testing::shared_dir() / "mocap" / "cmu" / file), file);
}

// Weights summing to one make linear blend skinning exact for rigid motion:
// moving the whole skeleton moves the body rigidly.
TEST(BodyMesh, RigidMotionOfTheSkeletonMovesTheBodyRigidly) {
  const Fitted f = fit(testing::source_dir() / "assets" / "mannequin" / "mannequin.bvh");
  ASSERT_FALSE(f.mesh.positions.empty());
  const std::vector<Vec3> rest = skin_positions(f.mesh, f.mesh.bind_pose);
  for (std::size_t i = 0; i < rest.size(); ++i) ASSERT_LT((rest[i] - f.mesh.positions[i]).norm(), 1e-12);

  mocap::Pose pose = mocap::rest_pose(f.skeleton);
  const Transform move =
      Eigen::Translation3d(1.5, -2.0, 0.25) * Eigen::AngleAxisd(0.7, Vec3(0.3, -0.2, 1).normalized());
  pose.translations[0] = move * pose.translations[0];
  pose.rotations[0] = core::Quat(move.rotation());
  const std::vector<Vec3> moved = skin_positions(f.mesh, mocap::forward_kinematics(f.skeleton, pose));
  for (std::size_t i = 0; i < moved.size(); ++i)
    ASSERT_LT((moved[i] - move * f.mesh.positions[i]).norm(), 1e-12) << "vertex " << i;
}

// At every joint inside a limb the bone above and the bone below blend the
// same two joints by the same amount at the same distance from the joint, so
// a bent knee or elbow opens no crack: measured as the knee's weight along the
// straight rest leg, which both tubes must agree on where they overlap.
TEST(BodyMesh, TubesMeetingAtAJointShareItsBlend) {
  const Fitted f = fit(testing::source_dir() / "assets" / "mannequin" / "mannequin.bvh");
  ASSERT_FALSE(f.mesh.positions.empty());
  for (const auto& [above, joint] : {std::pair{f.roles.left_leg.hip, f.roles.left_leg.knee},
                                     {f.roles.right_arm.shoulder, f.roles.right_arm.elbow}}) {
    SCOPED_TRACE(f.skeleton.joints[joint].name);
    const Vec3 at = f.mesh.bind_pose[joint].translation();
    const Vec3 axis = (at - f.mesh.bind_pose[above].translation()).normalized();
    const int below = f.skeleton.children(joint).front();
    const double reach = std::min((at - f.mesh.bind_pose[above].translation()).norm(),
                                  (f.mesh.bind_pose[below].translation() - at).norm());
    // (signed distance past the joint, weight of the joint) per tube.
    std::map<int, std::vector<std::pair<double, double>>> profile;
    for (const BodyPart& part : f.mesh.parts) {
      if (part.joint != above && part.joint != joint) continue;
      if ((part.end - part.start).normalized().dot(axis) < 0.999) continue;
      for (std::uint32_t i = part.first_vertex; i < part.first_vertex + part.vertex_count; ++i) {
        double w = 0.0;
        for (const Influence& influence : f.mesh.influences[i])
          if (influence.joint == joint) w += influence.weight;
        // Away from the bones' other ends, which blend with other joints.
        const double along = (f.mesh.positions[i] - at).dot(axis);
        if (std::abs(along) < 0.4 * reach) profile[part.joint].emplace_back(along, w);
      }
    }
    ASSERT_EQ(profile.size(), 2u);
    // Merged along the limb, the joint's weight never decreases: a tube that
    // switched sooner or later than its neighbour would break the order.
    std::vector<std::pair<double, double>> merged = profile[above];
    merged.insert(merged.end(), profile[joint].begin(), profile[joint].end());
    std::sort(merged.begin(), merged.end());
    for (std::size_t i = 1; i < merged.size(); ++i) {
      if (merged[i].first - merged[i - 1].first < 1e-9) continue;
      ASSERT_GE(merged[i].second, merged[i - 1].second - 1e-9) << "at " << merged[i].first << " m";
    }
    EXPECT_EQ(merged.front().second, 0.0);
    EXPECT_EQ(merged.back().second, 1.0);
    // Half and half at the joint itself.
    const auto at_joint = std::lower_bound(merged.begin(), merged.end(), std::pair{0.0, -1.0});
    ASSERT_NE(at_joint, merged.end());
    ASSERT_NE(at_joint, merged.begin());
    EXPECT_LE(std::prev(at_joint)->second, 0.5 + 1e-9);
    EXPECT_GE(at_joint->second, 0.5 - 1e-9);
  }
}

// A foot fitted to its joints' planted heights rests on the floor: with the
// mannequin standing in its rest pose, its lowest vertex is the floor (the
// lowest foot joint's height, minus no more than the thickness allowed).
TEST(BodyMesh, FeetNoThickerThanTheirJointsStandAboveTheFloor) {
  const Fitted f = fit(testing::source_dir() / "assets" / "mannequin" / "mannequin.bvh");
  ASSERT_FALSE(f.mesh.positions.empty());
  const std::vector<Transform> world = f.mesh.bind_pose;
  const mocap::LegRoles* legs[] = {&f.roles.left_leg, &f.roles.right_leg};
  // The floor under the lowest foot joint, 12 mm below the toe: thinner than
  // the toe tube the stature alone gives.
  double floor = std::numeric_limits<double>::infinity();
  for (const mocap::LegRoles* leg : legs) floor = std::min(floor, world[leg->toe].translation().z() - 0.012);
  std::vector<double> heights(f.skeleton.joints.size(), 0.0);
  for (const mocap::LegRoles* leg : legs) {
    heights[leg->ankle] = world[leg->ankle].translation().z() - floor;
    heights[leg->toe] = world[leg->toe].translation().z() - floor;
  }
  const auto lowest = [](const BodyMesh& mesh) {
    double z = std::numeric_limits<double>::infinity();
    for (const Vec3& p : mesh.positions) z = std::min(z, p.z());
    return z;
  };
  EXPECT_LT(lowest(f.mesh), floor - 0.005);  // unfitted, the toes go through it
  auto fitted = fit_body_mesh(f.skeleton, f.roles, world, heights);
  ASSERT_TRUE(fitted) << fitted.error().what();
  EXPECT_GE(lowest(*fitted), floor - 1e-9);
  EXPECT_LT(lowest(*fitted), floor + 0.002);
  EXPECT_EQ(fitted->positions.size(), f.mesh.positions.size());
}

TEST(BodyMesh, RefusesASkeletonWithoutHeight) {
  mocap::Skeleton skeleton;
  for (const char* name : {"Hips", "LeftUpLeg", "RightUpLeg"}) {
    mocap::Joint joint;
    joint.name = name;
    joint.parent = skeleton.joints.empty() ? -1 : 0;
    skeleton.joints.push_back(joint);
  }
  mocap::JointRoles roles;
  roles.pelvis = 0;
  roles.left_leg.hip = 1;
  roles.right_leg.hip = 2;
  const auto mesh = fit_body_mesh(skeleton, roles);
  ASSERT_FALSE(mesh.has_value());
  EXPECT_EQ(mesh.error().code, core::ErrorCode::kBadInput);
}

}  // namespace
}  // namespace eugene::exporters
