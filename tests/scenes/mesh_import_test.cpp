// Mesh import: the formats we allow come out in metres and Z up with the
// file's structure intact; everything else, and every broken file, is a clean
// kBadInput naming the file, never a crash.

#include "scenes/mesh_import.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/test_paths.h"

namespace eugene::scenes {
namespace {

namespace fs = std::filesystem;
using core::Vec3;

const fs::path kAssimpModels = "/usr/share/assimp/models";

fs::path write(const std::string& name, const std::string& content) {
  static const fs::path dir = eugene::testing::temp_dir("mesh_import");
  const fs::path path = dir / name;
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

// The unit cube [0, 1]^3 as six quads, the way modelling tools write OBJ.
const char* const kCubeObj =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

void expect_bounds(const TriangleMesh& mesh, const Vec3& min, const Vec3& max, double tol) {
  const Bounds b = bounds(mesh);
  EXPECT_TRUE(b.min.isApprox(min, tol) || (b.min - min).norm() < tol) << b.min.transpose();
  EXPECT_TRUE(b.max.isApprox(max, tol) || (b.max - max).norm() < tol) << b.max.transpose();
}

void expect_refused(const fs::path& path, const std::string& reason_part,
                    const MeshImportSettings& settings = {}) {
  const auto mesh = import_mesh(path, settings);
  ASSERT_FALSE(mesh.has_value()) << path;
  EXPECT_EQ(mesh.error().code, core::ErrorCode::kBadInput) << mesh.error().what();
  EXPECT_EQ(mesh.error().file, path.string());
  EXPECT_NE(mesh.error().message.find(reason_part), std::string::npos) << mesh.error().what();
}

TEST(MeshImport, ObjQuadsBecomeTwelveTrianglesOnSharedVertices) {
  const auto mesh = import_mesh(write("cube.obj", kCubeObj));
  ASSERT_TRUE(mesh) << mesh.error().what();
  EXPECT_EQ(mesh->triangles.size(), 12u);
  EXPECT_EQ(mesh->vertices.size(), 8u);
  EXPECT_FALSE(validate(*mesh));
  expect_bounds(*mesh, Vec3(0, 0, 0), Vec3(1, 1, 1), 1e-6);  // OBJ: axes kept
}

TEST(MeshImport, UnitAndUpAxisSettingsApply) {
  MeshImportSettings millimetres;
  millimetres.metres_per_unit = 0.001;
  const auto small = import_mesh(write("cube_mm.obj", kCubeObj), millimetres);
  ASSERT_TRUE(small);
  expect_bounds(*small, Vec3(0, 0, 0), Vec3(0.001, 0.001, 0.001), 1e-9);

  const auto box = import_mesh(write("slab.obj", "v 0 0 0\nv 2 0 0\nv 2 3 0\nv 0 3 5\nf 1 2 3\nf 1 3 4\n"),
                               MeshImportSettings{.up_axis = MeshUpAxis::kY});
  ASSERT_TRUE(box);
  expect_bounds(*box, Vec3(0, -5, 0), Vec3(2, 0, 3), 1e-9);  // file +Y up is now +Z
}

TEST(MeshImport, AsciiStlTetrahedron) {
  std::string stl = "solid tet\n";
  const char* facets[4][3] = {{"0 0 0", "1 0 0", "0 1 0"},
                              {"0 0 0", "0 0 1", "1 0 0"},
                              {"0 0 0", "0 1 0", "0 0 1"},
                              {"1 0 0", "0 0 1", "0 1 0"}};
  for (const auto& facet : facets) {
    stl += "facet normal 0 0 0\nouter loop\n";
    for (const char* v : facet) stl += std::string("vertex ") + v + "\n";
    stl += "endloop\nendfacet\n";
  }
  stl += "endsolid tet\n";
  const auto mesh = import_mesh(write("tet.stl", stl));
  ASSERT_TRUE(mesh) << mesh.error().what();
  EXPECT_EQ(mesh->triangles.size(), 4u);
  EXPECT_EQ(mesh->vertices.size(), 4u);  // joined
  expect_bounds(*mesh, Vec3(0, 0, 0), Vec3(1, 1, 1), 1e-6);
}

TEST(MeshImport, AsciiPlyQuad) {
  const auto mesh = import_mesh(write("quad.ply",
                                      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                                      "property float y\nproperty float z\nelement face 1\n"
                                      "property list uchar int vertex_indices\nend_header\n"
                                      "0 0 0\n2 0 0\n2 1 0.5\n0 1 0.5\n4 0 1 2 3\n"));
  ASSERT_TRUE(mesh) << mesh.error().what();
  EXPECT_EQ(mesh->triangles.size(), 2u);
  expect_bounds(*mesh, Vec3(0, 0, 0), Vec3(2, 1, 0.5), 1e-6);
}

TEST(MeshImport, ColladaUnitScaleAndUpAxisAreHonoured) {
  EUGENE_REQUIRE_SHARED();
  // Authored in centimetres, Z up: 0.76 m tall. assimp puts <unit> in the root
  // transform and turns the file Y up; both must be undone.
  const fs::path path = eugene::testing::shared_dir() /
                        "assets-ref/props/aws_bookstore/models/aws_robomaker_retail_BookshelfC_01/meshes/"
                        "aws_BookshelfC_01_collision.DAE";
  ASSERT_TRUE(fs::exists(path)) << path;
  const auto mesh = import_mesh(path);
  ASSERT_TRUE(mesh) << mesh.error().what();
  const Bounds b = bounds(*mesh);
  EXPECT_NEAR(b.min.z(), -0.0015, 1e-5);
  EXPECT_NEAR(b.max.z(), 0.759575, 1e-5);
  EXPECT_NEAR(b.extents().x(), 0.856936, 1e-5);
  EXPECT_NEAR(b.extents().y(), 0.872653, 1e-5);
}

TEST(MeshImport, ColladaYUpTestModelComesOutZUpInMetres) {
  const fs::path path = kAssimpModels / "Collada/duck.dae";  // centimetres, Y up
  if (!fs::exists(path)) GTEST_SKIP() << "assimp-testmodels not installed";
  const auto mesh = import_mesh(path);
  ASSERT_TRUE(mesh) << mesh.error().what();
  const Bounds b = bounds(*mesh);
  // The duck stands on its feet: file Y (0.099..1.64 m) is our Z.
  EXPECT_NEAR(b.min.z(), 0.0992937, 1e-5);
  EXPECT_NEAR(b.max.z(), 1.6397, 1e-4);
  EXPECT_NEAR(b.extents().x(), 0.961799 + 0.692985, 1e-4);
}

TEST(MeshImport, GltfIsTurnedZUp) {
  const fs::path path = kAssimpModels / "glTF2/BoxTextured-glTF/BoxTextured.gltf";
  if (!fs::exists(path)) GTEST_SKIP() << "assimp-testmodels not installed";
  const auto as_is = import_mesh(path, MeshImportSettings{.up_axis = MeshUpAxis::kZ});
  const auto z_up = import_mesh(path);
  ASSERT_TRUE(as_is && z_up);
  ASSERT_EQ(as_is->vertices.size(), z_up->vertices.size());
  for (std::size_t i = 0; i < as_is->vertices.size(); ++i) {
    const Vec3& y = as_is->vertices[i];
    EXPECT_TRUE(z_up->vertices[i].isApprox(Vec3(y.x(), -y.z(), y.y()), 1e-12) || (y.norm() < 1e-12));
  }
}

TEST(MeshImport, RefusesOtherFormatsWhateverTheyHold) {
  for (const char* name : {"rig.fbx", "scene.blend", "old.3ds", "thing.x", "mesh.off", "noext"}) {
    expect_refused(write(name, kCubeObj), "unsupported mesh format");
  }
  const auto mesh = import_mesh(write("RIG.FBX", "Kaydara FBX Binary  \x00"));
  ASSERT_FALSE(mesh);
  EXPECT_NE(mesh.error().message.find("'.fbx'"), std::string::npos);
  EXPECT_NE(mesh.error().message.find("OBJ, STL, PLY, glTF/GLB or COLLADA"), std::string::npos);
}

TEST(MeshImport, AnFbxNamedObjIsNotParsedAsFbx) {
  // Only the allowed importers are registered, so content sniffing cannot reach
  // the FBX reader; the OBJ reader finds no triangles.
  const fs::path fbx = kAssimpModels / "FBX/box.fbx";
  if (!fs::exists(fbx)) GTEST_SKIP() << "assimp-testmodels not installed";
  const fs::path disguised = eugene::testing::temp_dir("mesh_import_disguised") / "box.obj";
  fs::copy_file(fbx, disguised, fs::copy_options::overwrite_existing);
  const auto mesh = import_mesh(disguised);
  ASSERT_FALSE(mesh);
  EXPECT_EQ(mesh.error().code, core::ErrorCode::kBadInput);
}

TEST(MeshImport, OversizedFilesAreRefusedBeforeReading) {
  MeshImportSettings tight;
  tight.max_file_bytes = 64;
  expect_refused(write("big.obj", kCubeObj), "over the limit of 64", tight);
}

TEST(MeshImport, OutOfRangeIndexIsACleanError) {
  expect_refused(write("bad_face.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n"), "");
  expect_refused(write("bad_face.ply",
                       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                       "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                       "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"),
                 "");
}

TEST(MeshImport, EmptyAndGarbageFilesAreCleanErrors) {
  expect_refused(write("empty.obj", ""), "");
  expect_refused(write("lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n"), "no triangles");
  expect_refused(write("garbage.dae", "<COLLADA><library_geometries><geometry"), "");
  expect_refused(write("garbage.glb", std::string("glTF\x02\0\0\0\xff\xff\xff\x7f", 12)), "");
  expect_refused(write("garbage.stl", "solid x\nfacet normal 0 0 0\nouter loop\nvertex 0 0\n"), "");
}

TEST(MeshImport, MissingFile) {
  const auto mesh = import_mesh("/nonexistent/mesh.obj");
  ASSERT_FALSE(mesh);
  EXPECT_EQ(mesh.error().code, core::ErrorCode::kMissingInput);
}

TEST(MeshImport, DeliberatelyBrokenTestModelsGiveMeshesOrCleanErrors) {
  if (!fs::exists(kAssimpModels)) GTEST_SKIP() << "assimp-testmodels not installed";
  const std::vector<fs::path> files = {
      "invalid/empty.obj",
      "invalid/empty.ply",
      "invalid/malformed.obj",
      "invalid/malformed2.obj",
      "glTF2/IndexOutOfRange/IndexOutOfRange.gltf",
      "glTF2/IndexOutOfRange/AllIndicesOutOfRange.gltf",
      "glTF2/MissingBin/BoxTextured.gltf",
      "glTF2/RecursiveNodes/RecursiveNodes.gltf",
      "glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb",
      "glTF2/IncorrectVertexArrays/Cube.gltf",
      "glTF2/SchemaFailures/sceneWrongType.gltf",
      "glTF2/TestNoRootNode/SceneWithoutNodes.gltf",
      "glTF2/TestNoRootNode/NoScene.gltf",
      "glTF2/wrongTypes/badNumber.gltf",
      "glTF2/wrongTypes/badArray.gltf",
      "glTF2/wrongTypes/badUint.gltf",
      "STL/triangle_with_empty_solid.stl",
      "Collada/cube_emptyTags.dae",
  };
  int refused = 0;
  for (const fs::path& relative : files) {
    const fs::path path = kAssimpModels / relative;
    if (!fs::exists(path)) continue;
    const auto mesh = import_mesh(path);
    if (mesh) {
      EXPECT_FALSE(validate(*mesh)) << path;  // whatever got through is usable
    } else {
      ++refused;
      EXPECT_EQ(mesh.error().code, core::ErrorCode::kBadInput) << mesh.error().what();
      EXPECT_EQ(mesh.error().file, path.string());
      EXPECT_FALSE(mesh.error().message.empty());
    }
  }
  EXPECT_GE(refused, 8);
}

// The structural checks before assimp refuse hostile files, not real ones:
// every mesh of the third-party assets imports, and so do the test models'
// COLLADA files with a comma-decimal <unit meter="0,010000"> and glTF 1.0.
TEST(MeshImport, RealFilesPassTheChecksBeforeAssimp) {
  for (const char* file : {"Collada/teapots.DAE", "Collada/earthCylindrical.DAE",
                           "glTF/CesiumMilkTruck/CesiumMilkTruck.gltf", "glTF/TwoBoxes/TwoBoxes.gltf"}) {
    const fs::path path = kAssimpModels / file;
    if (!fs::exists(path)) GTEST_SKIP() << "assimp-testmodels not installed";
    const auto mesh = import_mesh(path);
    EXPECT_TRUE(mesh) << mesh.error().what();
  }
  const auto teapots = import_mesh(kAssimpModels / "Collada/teapots.DAE");
  ASSERT_TRUE(teapots);
  EXPECT_NEAR(bounds(*teapots).extents().x(), 1.0065, 1e-3);  // centimetres: the unit is applied
  EUGENE_REQUIRE_SHARED();
  int imported = 0;
  for (const auto& entry : fs::recursive_directory_iterator(testing::shared_dir() / "assets-ref")) {
    const std::string extension = entry.path().extension().string();
    if (!entry.is_regular_file() ||
        !(extension == ".dae" || extension == ".DAE" || extension == ".stl" || extension == ".STL" ||
          extension == ".obj" || extension == ".glb" || extension == ".gltf" || extension == ".ply"))
      continue;
    const auto mesh = import_mesh(entry.path());
    EXPECT_TRUE(mesh) << mesh.error().what();
    ++imported;
  }
  EXPECT_GT(imported, 50);
}

}  // namespace
}  // namespace eugene::scenes
