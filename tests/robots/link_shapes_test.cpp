// A robot's geometry as scene shapes: primitives as the URDF sizes them, a
// mesh read and scaled, a mirroring scale wound back outward.

#include "robots/link_shapes.h"

#include <filesystem>
#include <fstream>
#include <variant>

#include <gtest/gtest.h>

#include "robots/urdf_loader.h"
#include "tests/support/test_paths.h"

namespace eugene::robots {
namespace {

namespace fs = std::filesystem;

RobotModel mesh_robot(const std::string& scale) {
  const fs::path dir = testing::temp_dir("link_shapes_" + std::to_string(scale.size()) + scale.substr(0, 1));
  fs::copy_file(testing::test_data("urdf/meshes/tetra.stl"), dir / "tetra.stl",
                fs::copy_options::overwrite_existing);
  std::ofstream(dir / "r.urdf")
      << "<robot name=\"r\"><link name=\"a\"><visual><geometry><mesh filename=\"tetra.stl\" "
         "scale=\"" +
             scale + "\"/></geometry></visual></link></robot>\n";
  auto model = load_urdf(dir / "r.urdf");
  EXPECT_TRUE(model) << model.error().what();
  return *model;
}

TEST(LinkShapes, PrimitivesKeepTheUrdfSizes) {
  auto model = load_urdf(testing::test_data("urdf/two_link_arm.urdf"));
  ASSERT_TRUE(model);
  auto shapes = link_shapes(*model, GeometrySet::kCollision);
  ASSERT_TRUE(shapes) << shapes.error().what();
  ASSERT_EQ(shapes->size(), 2u);
  const auto& box = std::get<scenes::Box>((*shapes)[0].body.shape);
  EXPECT_TRUE(box.half_extents.isApprox(core::Vec3(0.1, 0.1, 0.05)));
  EXPECT_EQ((*shapes)[0].body.name, "base:collision0");
  const auto& mesh = std::get<scenes::TriangleMesh>((*shapes)[1].body.shape);
  EXPECT_EQ(mesh.triangles.size(), 4u);
  EXPECT_NEAR(scenes::bounds(mesh).extents().x(), 0.1, 1e-6);  // scale 0.1 of a unit tetrahedron
}

TEST(LinkShapes, AMirroringScaleKeepsTheTrianglesFacingOut) {
  auto plain = link_shapes(mesh_robot("1 1 1"), GeometrySet::kVisual);
  auto mirrored = link_shapes(mesh_robot("-1 1 1"), GeometrySet::kVisual);
  ASSERT_TRUE(plain && mirrored);
  const auto& a = std::get<scenes::TriangleMesh>(plain->front().body.shape);
  const auto& b = std::get<scenes::TriangleMesh>(mirrored->front().body.shape);
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  for (std::size_t t = 0; t < a.triangles.size(); ++t) {
    // Outward normal of the mirrored triangle = the mirror of the original's.
    const auto normal = [](const scenes::TriangleMesh& m, std::size_t i) {
      const auto& tri = m.triangles[i];
      return (m.vertices[tri[1]] - m.vertices[tri[0]]).cross(m.vertices[tri[2]] - m.vertices[tri[0]]).eval();
    };
    const core::Vec3 expected = normal(a, t).cwiseProduct(core::Vec3(-1, 1, 1));
    EXPECT_TRUE(normal(b, t).isApprox(expected, 1e-9)) << "triangle " << t;
  }
}

}  // namespace
}  // namespace eugene::robots
