#include "exporters/tessellate.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

namespace eugene::exporters {
namespace {

using core::Vec3;

double volume(const ShapeMesh& mesh) {
  double v = 0.0;
  for (const auto& t : mesh.triangles)
    v += mesh.positions[t[0]].dot(mesh.positions[t[1]].cross(mesh.positions[t[2]])) / 6.0;
  return v;
}

// Every primitive is convex and centred on its origin: each face and each
// vertex normal must point away from the origin, and the enclosed volume
// (positive only when every face winds counter-clockwise from outside) must
// be close to the exact one.
void check_convex(const scenes::Shape& shape, double exact, double tolerance, const std::string& label) {
  SCOPED_TRACE(label);
  const ShapeMesh mesh = tessellate(shape);
  ASSERT_FALSE(mesh.triangles.empty());
  ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    EXPECT_NEAR(mesh.normals[i].norm(), 1.0, 1e-12);
    EXPECT_GT(mesh.normals[i].dot(mesh.positions[i]), 0.0) << "vertex " << i;
  }
  for (const auto& t : mesh.triangles) {
    const Vec3 n =
        (mesh.positions[t[1]] - mesh.positions[t[0]]).cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
    ASSERT_GT(n.norm(), 0.0) << "degenerate triangle";
    EXPECT_GT(n.dot(mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]), 0.0);
  }
  EXPECT_NEAR(volume(mesh), exact, tolerance * exact);
}

TEST(Tessellate, PrimitivesAreOutwardAndEncloseTheirVolume) {
  const double pi = core::kPi;
  check_convex(scenes::Box{Vec3(0.5, 1.0, 2.0)}, 8.0, 1e-12, "box");
  check_convex(scenes::Cylinder{0.3, 1.5}, pi * 0.09 * 1.5, 0.01, "cylinder");
  check_convex(scenes::Sphere{0.7}, 4.0 / 3.0 * pi * std::pow(0.7, 3), 0.03, "sphere");
  check_convex(scenes::Capsule{0.2, 0.8}, pi * 0.04 * 0.8 + 4.0 / 3.0 * pi * 0.008, 0.03, "capsule");
}

TEST(Tessellate, TriangleMeshesAreFlatShadedWithoutDegenerateFaces) {
  scenes::TriangleMesh tetra;
  tetra.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {5, 5, 5}};
  tetra.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}, {4, 4, 4}, {0, 1, 1}};
  const ShapeMesh mesh = tessellate(tetra);
  ASSERT_EQ(mesh.triangles.size(), 4u);
  EXPECT_EQ(mesh.positions.size(), 12u);
  EXPECT_NEAR(volume(mesh), 1.0 / 6.0, 1e-12);
  for (const auto& t : mesh.triangles) {
    const Vec3 n =
        (mesh.positions[t[1]] - mesh.positions[t[0]]).cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
    for (std::uint32_t i : t) EXPECT_NEAR(mesh.normals[i].dot(n.normalized()), 1.0, 1e-12);
  }
}

}  // namespace
}  // namespace eugene::exporters
