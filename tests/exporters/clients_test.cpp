// The GLB as real third-party clients see it: Blender's glTF importer and
// three.js's GLTFLoader with its animation mixer must pose the walker where
// Eugene's own forward kinematics puts it. The setup installs both; their
// absence is a failure that says to run it, not a skip.

#include <array>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "exporters/fbx_export.h"
#include "tests/exporters/client_support.h"

namespace eugene::exporters {
namespace {

namespace fs = std::filesystem;
using client_testing::kActor;
using client_testing::Walker;
using core::Vec3;

// Both clients evaluate poses in float32 (Blender's matrices, three.js's
// typed arrays): about 1e-6 m at these coordinates. A millimetre is what a
// viewer can tell apart.
constexpr double kTolerance = 1e-3;  // [m]

// The largest difference [m] between the box of Blender's unposed mesh and
// the box of Eugene's body in its bind pose.
double bounds_error(const nlohmann::json& bounds, const BodyMesh& mesh) {
  Vec3 low = mesh.positions.front(), high = low;
  for (const Vec3& p : mesh.positions) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  return std::max((client_testing::vec3(bounds.at(0)) - low).cwiseAbs().maxCoeff(),
                  (client_testing::vec3(bounds.at(1)) - high).cwiseAbs().maxCoeff());
}

TEST(Clients, BlenderImportsTheGlbWithEugenesSkeletonTimingAndPoses) {
  const fs::path dir = testing::temp_dir("clients-blender");
  const Walker w = client_testing::write_walker(dir);
  ASSERT_FALSE(w.glb.empty());
  const nlohmann::json report = client_testing::blender_inspect(w.glb, w);
  ASSERT_TRUE(report.is_object());

  EXPECT_DOUBLE_EQ(report["fps"].get<double>(), w.clip.fps);
  // glTF time 0 is Blender frame 0, one frame per Eugene frame.
  EXPECT_EQ(report["frame_range"], nlohmann::json::array({0.0, static_cast<double>(w.last())}));
  ASSERT_EQ(report["armatures"].size(), 1u);
  EXPECT_EQ(report["armatures"][0]["name"], kActor);
  std::set<std::string> bones, joints;
  for (const auto& bone : report["armatures"][0]["bones"]) bones.insert(bone.get<std::string>());
  for (int j = 0; j < w.clip.skeleton.size(); ++j) joints.insert(w.node(j));
  EXPECT_EQ(bones, joints);
  ASSERT_EQ(report["skins"].size(), 1u);
  EXPECT_EQ(report["skins"][0]["name"], std::string(kActor) + ":body");
  EXPECT_EQ(report["skins"][0]["groups"], w.clip.skeleton.size());
  // The unposed body stays where it was bound (the nodes carry the bind pose).
  EXPECT_LT(bounds_error(report["skins"][0]["rest_bounds"], w.mesh), kTolerance);

  const int hand = w.roles.left_arm.wrist;
  const std::array frames{0, w.middle(), w.last()};
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const double error =
        (client_testing::vec3(report["heads"][w.node(hand)][f]) - w.joint_positions(frames[f])[hand]).norm();
    EXPECT_LT(error, kTolerance) << "frame " << frames[f];
    std::printf("Blender GLB frame %d: %s error %.3g m\n", frames[f], w.node(hand).c_str(), error);
  }
  const double worst = client_testing::blender_head_error(report, w);
  EXPECT_LT(worst, kTolerance);
  std::printf("Blender GLB: largest bone head error over all joints %.3g m\n", worst);
}

// Blender's armatures, unposed bodies and posed wrists for the two walkers
// "alice" and "bob" (the second on `shifted`), from the GLB or the FBX made of it.
void expect_an_armature_per_actor(const nlohmann::json& report, const Walker& w, const mocap::Clip& shifted) {
  ASSERT_EQ(report["armatures"].size(), 2u);
  ASSERT_EQ(report["skins"].size(), 2u);
  const int hand = w.roles.left_arm.wrist;
  for (int a = 0; a < 2; ++a) {
    const std::string actor = a == 0 ? "alice" : "bob";
    SCOPED_TRACE(actor);
    EXPECT_EQ(report["armatures"][a]["name"], actor);
    std::set<std::string> bones, joints;
    for (const auto& bone : report["armatures"][a]["bones"]) bones.insert(bone.get<std::string>());
    for (const mocap::Joint& joint : w.clip.skeleton.joints) joints.insert(actor + ":" + joint.name);
    EXPECT_EQ(bones, joints);
    EXPECT_EQ(report["skins"][a]["name"], actor + ":body");
    EXPECT_LT(bounds_error(report["skins"][a]["rest_bounds"], w.mesh), kTolerance);
    const mocap::Clip& clip = a == 0 ? w.clip : shifted;
    const std::array frames{0, w.middle(), w.last()};
    for (std::size_t f = 0; f < frames.size(); ++f) {
      const Vec3 eugene =
          mocap::forward_kinematics(clip.skeleton, clip.frames[frames[f]])[hand].translation();
      const Vec3 blender =
          client_testing::vec3(report["heads"][actor + ":" + w.clip.skeleton.joints[hand].name][f]);
      EXPECT_LT((blender - eugene).norm(), kTolerance) << "frame " << frames[f];
    }
  }
}

TEST(Clients, BlenderMakesAnArmaturePerActorFromTheGlbAndTheFbx) {
  const fs::path dir = testing::temp_dir("clients-blender-pair");
  const Walker w = client_testing::write_walker(dir);
  ASSERT_FALSE(w.glb.empty());
  // The same walk twice, the second 1.2 m to the left.
  mocap::Clip shifted = w.clip;
  for (mocap::Pose& pose : shifted.frames) pose.translations[0] += Vec3(0.0, 1.2, 0.0);
  ExportScene scene;
  scene.name = "pair";
  scene.fps = w.clip.fps;
  scene.actors.push_back({"alice", &w.clip.skeleton, &w.clip, w.mesh});
  scene.actors.push_back({"bob", &w.clip.skeleton, &shifted, w.mesh});
  const fs::path glb = dir / "pair.glb";
  const auto written = write_gltf(scene, glb, GltfFormat::kGlb);
  ASSERT_TRUE(written.has_value()) << written.error().what();
  {
    SCOPED_TRACE("GLB");
    const nlohmann::json report = client_testing::blender_inspect(glb, w);
    ASSERT_TRUE(report.is_object());
    expect_an_armature_per_actor(report, w, shifted);
  }
#ifdef EUGENE_WITH_FBX
  SCOPED_TRACE("FBX");
  const fs::path fbx = dir / "pair.fbx";
  const auto converted = write_fbx(glb, fbx, w.clip.fps);
  ASSERT_TRUE(converted.has_value()) << converted.error().what();
  const nlohmann::json report = client_testing::blender_inspect(fbx, w);
  ASSERT_TRUE(report.is_object());
  expect_an_armature_per_actor(report, w, shifted);
#endif
}

TEST(Clients, ThreeJsPosesTheGlbLikeEugene) {
  const fs::path dir = testing::temp_dir("clients-three");
  const Walker w = client_testing::write_walker(dir);
  ASSERT_FALSE(w.glb.empty());
  const int hand = w.roles.left_arm.wrist;
  const fs::path script = testing::source_dir() / "tools" / "validate" / "three-check.mjs";
  const client_testing::Command c = client_testing::run(
      "node " + client_testing::quoted(script) + " " + client_testing::quoted(w.glb) + " " + w.node(hand) +
      " " + std::to_string(w.clip.fps) + " 0 " + std::to_string(w.middle()) + " " + std::to_string(w.last()));
  ASSERT_EQ(c.status, 0) << "three.js could not check the GLB (" << client_testing::kSetupHint << "):\n"
                         << c.output;
  const nlohmann::json report = nlohmann::json::parse(c.output, nullptr, false);
  ASSERT_TRUE(report.is_object()) << c.output;

  ASSERT_EQ(report["animations"].size(), 1u);
  EXPECT_NEAR(report["animations"][0]["duration"].get<double>(), w.last() / w.clip.fps, 1e-6);
  EXPECT_EQ(report["bones"], w.clip.skeleton.size());
  const std::array frames{0, w.middle(), w.last()};
  for (std::size_t f = 0; f < frames.size(); ++f) {
    // glTF (Y up) -> Eugene (Z up): the inverse of the exporter's (x, y, z) -> (x, z, -y).
    const Vec3 yup = client_testing::vec3(report["positions"][f]);
    const Vec3 position(yup.x(), -yup.z(), yup.y());
    const double error = (position - w.joint_positions(frames[f])[hand]).norm();
    EXPECT_LT(error, kTolerance) << "frame " << frames[f];
    std::printf("three.js frame %d: %s error %.3g m\n", frames[f], w.node(hand).c_str(), error);
  }
}

}  // namespace
}  // namespace eugene::exporters
