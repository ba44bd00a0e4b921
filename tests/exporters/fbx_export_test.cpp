#include "exporters/fbx_export.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <Eigen/Dense>
#include <assimp/Importer.hpp>

#include "core/files.h"
#include "tests/exporters/assimp_pose.h"
#include "tests/exporters/client_support.h"

namespace eugene::exporters {
namespace {

namespace fs = std::filesystem;
using client_testing::kActor;
using client_testing::Walker;
using core::Vec3;

// FBX curves and Blender's pose evaluation are float32 and the file is in
// centimetres: about 1e-6 m at the walker's 1-3 m coordinates, measured.
// assimp is held to the 1e-4 m of the glTF round trip, Blender to the
// millimetre a studio can see (a frame late is 3 cm at walking speed).
constexpr double kAssimpTolerance = 1e-4;   // [m]
constexpr double kBlenderTolerance = 1e-3;  // [m]

// FBX (Y up, file units) -> Eugene (Z up, metres): the inverse of Blender's
// export axes, scaled by the file's centimetres per unit.
Vec3 to_eugene(const aiVector3D& v, double metres_per_unit) { return Vec3(v.x, -v.z, v.y) * metres_per_unit; }

double metres_per_unit(const aiScene& scene) {
  float cm_per_unit = 0.0f;
  EXPECT_TRUE(scene.mMetaData != nullptr && scene.mMetaData->Get("UnitScaleFactor", cm_per_unit))
      << "the FBX names no unit";
  return cm_per_unit / 100.0;
}

using assimp_testing::BodyVertices;
using assimp_testing::find_node;
using assimp_testing::posed_nodes;
using assimp_testing::skinned_vertices;

// The largest distance [m, Eugene world] between assimp's joint world
// positions and Eugene's forward kinematics at `frame`.
double joint_error(const aiScene& scene, const Walker& w, int frame) {
  const std::map<std::string, aiMatrix4x4> world = posed_nodes(scene, static_cast<unsigned>(frame));
  const std::vector<Vec3> expected = w.joint_positions(frame);
  const double scale = metres_per_unit(scene);
  double worst = 0.0;
  for (int j = 0; j < w.clip.skeleton.size(); ++j)
    worst =
        std::max(worst, (to_eugene(world.at(w.node(j)) * aiVector3D(0, 0, 0), scale) - expected[j]).norm());
  return worst;
}

using Matrix4 = Eigen::Matrix4d;

Matrix4 eigen(const aiMatrix4x4& m) {
  Matrix4 out;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out(r, c) = m[r][c];
  return out;
}

// The map FBX file coordinates -> Eugene world [m], as a matrix.
Matrix4 file_to_eugene(double metres_per_unit) {
  Matrix4 k = Matrix4::Identity();
  k.topLeftCorner<3, 3>() << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  k.topLeftCorner<3, 3>() *= metres_per_unit;
  return k;
}

// The skinned body as assimp sees it.
struct FileSkin {
  const aiMesh* mesh = nullptr;
  Matrix4 rest_to_eugene;  // the mesh's vertices -> Eugene world at rest
};

FileSkin file_skin(const aiScene& scene, const Walker& w) {
  FileSkin skin;
  int skins = 0;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m)
    if (scene.mMeshes[m]->mNumBones > 0) {
      skin.mesh = scene.mMeshes[m];
      ++skins;
    }
  EXPECT_EQ(skins, 1) << "one skinned body expected";
  const aiNode* holder = find_node(scene.mRootNode, std::string(kActor) + ":body");
  EXPECT_NE(holder, nullptr) << "no node " << kActor << ":body";
  if (skin.mesh == nullptr || holder == nullptr) return {};
  aiMatrix4x4 rest;
  for (const aiNode* n = holder; n != nullptr; n = n->mParent) rest = n->mTransformation * rest;
  skin.rest_to_eugene = file_to_eugene(metres_per_unit(scene)) * eigen(rest);
  for (unsigned b = 0; b < skin.mesh->mNumBones; ++b) {
    const std::string name = skin.mesh->mBones[b]->mName.C_Str();
    const int joint = w.clip.skeleton.find(name.substr(std::string(kActor).size() + 1));
    EXPECT_GE(joint, 0) << "bone " << name << " is no joint";
    if (joint < 0) return {};
  }
  return skin;
}

// The largest distance [m, Eugene world] between assimp's skinned body and
// Eugene's (forward kinematics + linear blend skinning) at `frames`. The
// file's unposed vertices must be Eugene's bind-pose vertices (the GLB's
// nodes carry the bind pose, so Blender keeps the body where it was bound):
// that pairs them, and every Eugene vertex must be found.
std::vector<double> skinning_errors(const aiScene& scene, const Walker& w, const std::vector<int>& frames) {
  const FileSkin skin = file_skin(scene, w);
  if (skin.mesh == nullptr) return std::vector<double>(frames.size(), 1e9);
  const BodyVertices body(w.mesh);
  const aiMesh* mesh = skin.mesh;
  std::vector<std::size_t> pair(mesh->mNumVertices, SIZE_MAX);
  std::set<BodyVertices::Cell> seen;
  const Eigen::Matrix3d normal_map = skin.rest_to_eugene.topLeftCorner<3, 3>();
  for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
    const Vec3 rest = (skin.rest_to_eugene *
                       Vec3(mesh->mVertices[v].x, mesh->mVertices[v].y, mesh->mVertices[v].z).homogeneous())
                          .head<3>();
    const Vec3 normal =
        (normal_map * Vec3(mesh->mNormals[v].x, mesh->mNormals[v].y, mesh->mNormals[v].z)).normalized();
    pair[v] = body.find(rest, normal, 1e-4);
    if (pair[v] == SIZE_MAX) {
      ADD_FAILURE() << "file vertex " << v << " at " << rest.transpose() << " is none of Eugene's";
      return std::vector<double>(frames.size(), 1e9);
    }
    seen.insert(BodyVertices::cell(w.mesh.positions[pair[v]]));
  }
  // Blender keeps one of coinciding vertices with equal attributes, so count
  // positions, not vertices.
  std::set<BodyVertices::Cell> wanted;
  for (const Vec3& p : w.mesh.positions) wanted.insert(BodyVertices::cell(p));
  EXPECT_EQ(seen, wanted) << "rest positions lost in the FBX";

  std::vector<double> worst;
  for (int frame : frames) {
    const std::vector<Vec3> expected =
        skin_positions(w.mesh, mocap::forward_kinematics(w.clip.skeleton, w.clip.frames[frame]));
    const std::map<std::string, aiMatrix4x4> world = posed_nodes(scene, static_cast<unsigned>(frame));
    const std::vector<aiVector3D> posed = skinned_vertices(*mesh, world);
    double error = 0.0;
    for (unsigned v = 0; v < mesh->mNumVertices; ++v)
      error = std::max(error, (to_eugene(posed[v], metres_per_unit(scene)) - expected[pair[v]]).norm());
    worst.push_back(error);
  }
  return worst;
}

TEST(FbxExport, MannequinWalkRoundTripsThroughAssimpAndBlender) {
#ifndef EUGENE_WITH_FBX
  GTEST_SKIP() << "built without FBX export (EUGENE_WITH_FBX=OFF)";
#endif
  ASSERT_TRUE(fbx_export_available()) << "blender is not on PATH: " << client_testing::kSetupHint;
  const fs::path dir = testing::temp_dir("fbx-walker");
  const Walker w = client_testing::write_walker(dir);
  ASSERT_FALSE(w.glb.empty());
  const fs::path fbx = dir / "walker.fbx";
  const auto start = std::chrono::steady_clock::now();
  const auto written = write_fbx(w.glb, fbx, w.clip.fps);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(written.has_value()) << written.error().what();
  std::printf("FBX of %d frames: %ju bytes in %.2f s (GLB %ju bytes)\n", w.clip.frame_count(),
              static_cast<std::uintmax_t>(fs::file_size(fbx)), seconds,
              static_cast<std::uintmax_t>(fs::file_size(w.glb)));

  // The same GLB gives the same bytes (no clock, no hash randomisation).
  ASSERT_TRUE(write_fbx(w.glb, dir / "again.fbx", w.clip.fps).has_value());
  EXPECT_EQ(core::read_file(fbx, 64u << 20).value(), core::read_file(dir / "again.fbx", 64u << 20).value());

  // (a) assimp: the skeleton under the same names, one key per frame at the
  // clip's rate, joints and skinned vertices where Eugene puts them.
  Assimp::Importer importer;
  const aiScene* back = importer.ReadFile(fbx.string(), aiProcess_ValidateDataStructure);
  ASSERT_NE(back, nullptr) << importer.GetErrorString();
  const mocap::Skeleton& skeleton = w.clip.skeleton;
  for (int j = 0; j < skeleton.size(); ++j) {
    const aiNode* node = find_node(back->mRootNode, w.node(j));
    ASSERT_NE(node, nullptr) << w.node(j);
    const int parent = skeleton.joints[j].parent;
    EXPECT_EQ(parent < 0 ? std::string(kActor) : w.node(parent), node->mParent->mName.C_Str());
  }
  ASSERT_EQ(back->mNumAnimations, 1u);
  const aiAnimation* animation = back->mAnimations[0];
  const int frames = w.clip.frame_count();
  EXPECT_DOUBLE_EQ(animation->mTicksPerSecond, w.clip.fps);
  EXPECT_NEAR(animation->mDuration / animation->mTicksPerSecond, (frames - 1) / w.clip.fps, 1e-6);
  std::set<std::string> animated;
  for (unsigned c = 0; c < animation->mNumChannels; ++c) {
    const aiNodeAnim* channel = animation->mChannels[c];
    animated.insert(channel->mNodeName.C_Str());
    ASSERT_EQ(channel->mNumRotationKeys, static_cast<unsigned>(frames)) << channel->mNodeName.C_Str();
    ASSERT_EQ(channel->mNumPositionKeys, static_cast<unsigned>(frames)) << channel->mNodeName.C_Str();
    for (int i = 0; i < frames; ++i)
      ASSERT_NEAR(channel->mRotationKeys[i].mTime / animation->mTicksPerSecond, i / w.clip.fps, 1e-6);
  }
  for (int j = 0; j < skeleton.size(); ++j) EXPECT_TRUE(animated.contains(w.node(j))) << w.node(j);
  const std::vector<int> checked{0, w.middle(), w.last()};
  const std::vector<double> vertices = skinning_errors(*back, w, checked);
  for (std::size_t f = 0; f < checked.size(); ++f) {
    const double joints = joint_error(*back, w, checked[f]);
    EXPECT_LT(joints, kAssimpTolerance) << "frame " << checked[f];
    EXPECT_LT(vertices[f], kAssimpTolerance) << "frame " << checked[f];
    std::printf("assimp frame %d: largest joint error %.3g m, skinned vertex error %.3g m\n", checked[f],
                joints, vertices[f]);
  }

  // (b) Blender: one armature named after the actor with every joint as a
  // bone, the file's rate, time 0 on Blender's FBX frame 1, and the bones
  // where Eugene's joints are.
  const nlohmann::json report = client_testing::blender_inspect(fbx, w);
  ASSERT_TRUE(report.is_object());
  EXPECT_DOUBLE_EQ(report["fps"].get<double>(), w.clip.fps);
  EXPECT_EQ(report["frame_range"], nlohmann::json::array({1.0, static_cast<double>(frames)}));
  ASSERT_EQ(report["armatures"].size(), 1u);
  EXPECT_EQ(report["armatures"][0]["name"], kActor);
  std::set<std::string> bones, joints;
  for (const auto& bone : report["armatures"][0]["bones"]) bones.insert(bone.get<std::string>());
  for (int j = 0; j < skeleton.size(); ++j) joints.insert(w.node(j));
  EXPECT_EQ(bones, joints);
  ASSERT_EQ(report["skins"].size(), 1u);
  EXPECT_EQ(report["skins"][0]["groups"], skeleton.size());
  const double worst = client_testing::blender_head_error(report, w);
  EXPECT_LT(worst, kBlenderTolerance);
  const int hand = w.roles.left_arm.wrist;
  for (int f = 0; f < 3; ++f) {
    const int frame = std::array{0, w.middle(), w.last()}[f];
    const double error =
        (client_testing::vec3(report["heads"][w.node(hand)][f]) - w.joint_positions(frame)[hand]).norm();
    EXPECT_LT(error, kBlenderTolerance) << "frame " << frame;
    std::printf("Blender FBX frame %d: %s error %.3g m\n", frame, w.node(hand).c_str(), error);
  }
  std::printf("Blender FBX: largest bone head error over all joints %.3g m\n", worst);
}

TEST(FbxExport, WithoutBlenderItFailsClearlyAndWritesNothing) {
  const fs::path dir = testing::temp_dir("fbx-no-blender");
  ASSERT_TRUE(core::write_file_atomic(dir / "old.fbx", "an earlier export").has_value());
  ASSERT_TRUE(core::write_file_atomic(dir / "scene.glb", "glTF").has_value());
  const char* path = std::getenv("PATH");
  const std::string saved = path == nullptr ? "" : path;
  ::setenv("PATH", (dir / "no-tools-here").c_str(), 1);
  const bool available = fbx_export_available();
  const auto refused = write_fbx(dir / "scene.glb", dir / "new.fbx", 30.0);
  const auto kept = write_fbx(dir / "scene.glb", dir / "old.fbx", 30.0);
  ::setenv("PATH", saved.c_str(), 1);

  EXPECT_FALSE(available);
  ASSERT_FALSE(refused.has_value());
  EXPECT_EQ(refused.error().code, core::ErrorCode::kUsage);
  EXPECT_EQ(refused.error().message,
            "FBX export needs Blender (Debian package blender): install it or choose --format glb");
  EXPECT_FALSE(fs::exists(dir / "new.fbx"));
  ASSERT_FALSE(kept.has_value());
  EXPECT_EQ(core::read_file(dir / "old.fbx", 1024).value(), "an earlier export");
}

// Blender runs and fails (the GLB is not one), the folder cannot be written,
// the GLB is missing: an error naming the cause each time, an earlier export
// left as it was and no temporary file behind.
TEST(FbxExport, AFailedConversionLeavesNoFileAndKeepsAnOldOne) {
#ifndef EUGENE_WITH_FBX
  GTEST_SKIP() << "built without FBX export (EUGENE_WITH_FBX=OFF)";
#endif
  ASSERT_TRUE(fbx_export_available()) << "blender is not on PATH: " << client_testing::kSetupHint;
  const fs::path dir = testing::temp_dir("fbx-fail");
  ASSERT_TRUE(core::write_file_atomic(dir / "scene.fbx", "an earlier export").has_value());
  ASSERT_TRUE(core::write_file_atomic(dir / "broken.glb", "glTF, but not really").has_value());

  const auto broken = write_fbx(dir / "broken.glb", dir / "scene.fbx", 30.0);
  ASSERT_FALSE(broken.has_value());
  EXPECT_EQ(broken.error().code, core::ErrorCode::kInternal);
  EXPECT_NE(broken.error().message.find("Blender could not convert"), std::string::npos)
      << broken.error().what();
  // Blender's own reason, not its closing "script failed".
  EXPECT_EQ(broken.error().message.find("script failed"), std::string::npos) << broken.error().what();
  std::printf("%s\n", broken.error().what().c_str());
  EXPECT_EQ(core::read_file(dir / "scene.fbx", 1024).value(), "an earlier export");

  const auto missing = write_fbx(dir / "absent.glb", dir / "scene.fbx", 30.0);
  ASSERT_FALSE(missing.has_value());
  EXPECT_EQ(missing.error().code, core::ErrorCode::kMissingInput);

  const auto impossible = write_fbx(dir / "broken.glb", dir / "broken.glb" / "scene.fbx", 30.0);
  ASSERT_FALSE(impossible.has_value());
  EXPECT_EQ(impossible.error().code, core::ErrorCode::kCannotWrite);
  EXPECT_NE(impossible.error().what().find("scene.fbx"), std::string::npos) << impossible.error().what();

  const auto bad_rate = write_fbx(dir / "broken.glb", dir / "scene.fbx", 0.0);
  ASSERT_FALSE(bad_rate.has_value());
  EXPECT_EQ(bad_rate.error().code, core::ErrorCode::kInternal);

  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(dir)) left.push_back(entry.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"broken.glb", "scene.fbx"}));
  EXPECT_EQ(core::read_file(dir / "scene.fbx", 1024).value(), "an earlier export");
}

}  // namespace
}  // namespace eugene::exporters
