#include "exporters/gltf_export.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <assimp/Importer.hpp>
#include <nlohmann/json.hpp>

#include "core/files.h"
#include "mocap/bvh.h"
#include "mocap/roles.h"
#include "render/glb_reader.h"
#include "tests/exporters/assimp_pose.h"
#include "tests/support/gltf_json.h"
#include "tests/support/test_paths.h"

namespace eugene::exporters {
namespace {

namespace fs = std::filesystem;
using core::Transform;
using core::Vec3;

// glTF (Y up) -> Eugene (Z up): the inverse of the exporter's (x, y, z) -> (x, z, -y).
Vec3 to_eugene(const aiVector3D& v) { return {v.x, -v.z, v.y}; }

struct Loaded {
  mocap::Clip clip;
  mocap::JointRoles roles;
  BodyMesh mesh;
};

// A clip cut to at most `frames` frames with its fitted body.
Loaded load(const fs::path& bvh, int frames) {
  Loaded out;
  auto read = mocap::read_bvh(bvh);
  EXPECT_TRUE(read.has_value()) << (read ? "" : read.error().what());
  if (!read) return out;
  out.clip = std::move(read->clip);
  if (out.clip.frame_count() > frames) out.clip.frames.resize(frames);
  auto roles = mocap::find_roles(out.clip.skeleton);
  EXPECT_TRUE(roles.has_value());
  if (!roles) return out;
  out.roles = *roles;
  auto mesh = fit_body_mesh(out.clip.skeleton, out.roles, choose_bind_pose(out.clip, out.roles));
  EXPECT_TRUE(mesh.has_value()) << (mesh ? "" : mesh.error().what());
  if (mesh) out.mesh = std::move(*mesh);
  return out;
}

ExportActor actor(const std::string& name, const Loaded& loaded) {
  return {name, &loaded.clip.skeleton, &loaded.clip, loaded.mesh};
}

struct Validation {
  int errors = -1, warnings = -1;
  std::string output;
};

// The Khronos validator through tools/validate (installed by scripts/setup.sh).
Validation validate(const fs::path& file) {
  const fs::path script = testing::source_dir() / "tools" / "validate" / "validate-gltf.mjs";
  Validation v;
  const std::string command = "node '" + script.string() + "' '" + file.string() + "' 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  if (!pipe) return v;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe.get()) != nullptr) v.output += buffer.data();
  std::smatch m;
  if (std::regex_search(v.output, m, std::regex(R"(: errors (\d+), warnings (\d+))"))) {
    v.errors = std::stoi(m[1]);
    v.warnings = std::stoi(m[2]);
  }
  return v;
}

void expect_valid(const fs::path& file) {
  const Validation v = validate(file);
  ASSERT_GE(v.errors, 0) << "the glTF validator did not run (run scripts/setup.sh to install node and "
                            "tools/validate):\n"
                         << v.output;
  EXPECT_EQ(v.errors, 0) << v.output;
  std::printf("validator on %s: %d errors, %d warnings\n", file.filename().c_str(), v.errors, v.warnings);
}

using assimp_testing::BodyVertices;
using assimp_testing::find_node;
using assimp_testing::posed_nodes;
using assimp_testing::skinned_vertices;

// The largest distance [m, Eugene world] between the re-imported actor's
// skinned vertices and Eugene's own (forward kinematics + linear blend
// skinning) at one frame; every Eugene vertex must be found in the file.
double skinning_error(const aiScene& scene, const std::string& name, const Loaded& loaded, int frame) {
  const std::vector<Vec3> expected =
      skin_positions(loaded.mesh, mocap::forward_kinematics(loaded.clip.skeleton, loaded.clip.frames[frame]));
  const BodyVertices body(loaded.mesh);
  const std::map<std::string, aiMatrix4x4> world = posed_nodes(scene, static_cast<unsigned>(frame));
  std::set<std::size_t> found;
  double worst = 0.0;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh* mesh = scene.mMeshes[m];
    if (std::string(mesh->mName.C_Str()) != name + ":body") continue;
    const std::vector<aiVector3D> posed = skinned_vertices(*mesh, world);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const std::size_t best = body.find(to_eugene(mesh->mVertices[v]), to_eugene(mesh->mNormals[v]), 1e-5);
      if (best == SIZE_MAX) {
        ADD_FAILURE() << "file vertex " << v << " is none of Eugene's";
        return 1e9;
      }
      found.insert(best);
      worst = std::max(worst, (to_eugene(posed[v]) - expected[best]).norm());
    }
  }
  EXPECT_EQ(found.size(), loaded.mesh.positions.size()) << "vertices lost in the file";
  return worst;
}

const aiScene* import(Assimp::Importer& importer, const fs::path& file) {
  const aiScene* scene = importer.ReadFile(file.string(), aiProcess_ValidateDataStructure);
  EXPECT_NE(scene, nullptr) << importer.GetErrorString();
  return scene;
}

// The round trip of one actor: joints, timing, and skinned vertices.
void check_round_trip(const Loaded& loaded, const std::string& label) {
  SCOPED_TRACE(label);
  ASSERT_FALSE(loaded.mesh.positions.empty());
  ExportScene scene;
  scene.fps = loaded.clip.fps;
  scene.generator = "eugene test";
  scene.actors.push_back(actor("walker", loaded));
  const fs::path out = testing::temp_dir("gltf-" + label) / "walker.glb";
  const auto written = write_gltf(scene, out, GltfFormat::kGlb);
  ASSERT_TRUE(written.has_value()) << written.error().what();
  expect_valid(out);

  Assimp::Importer importer;
  const aiScene* back = import(importer, out);
  ASSERT_NE(back, nullptr);
  const mocap::Skeleton& skeleton = loaded.clip.skeleton;
  for (int j = 0; j < skeleton.size(); ++j) {
    const mocap::Joint& joint = skeleton.joints[j];
    const aiNode* node = find_node(back->mRootNode, "walker:" + joint.name);
    ASSERT_NE(node, nullptr) << joint.name;
    const std::string parent = joint.parent < 0 ? "walker" : "walker:" + skeleton.joints[joint.parent].name;
    EXPECT_EQ(parent, node->mParent->mName.C_Str());
    // The nodes' own transforms are the bind pose, where importers that
    // build a rest pose from them (Blender) keep the body.
    aiMatrix4x4 world = node->mTransformation;
    for (const aiNode* above = node->mParent; above != nullptr; above = above->mParent)
      world = above->mTransformation * world;
    const Vec3 origin = to_eugene(world * aiVector3D(0, 0, 0));
    const Vec3 x_axis = to_eugene(world * aiVector3D(1, 0, 0)) - origin;
    EXPECT_LT((origin - loaded.mesh.bind_pose[j].translation()).norm(), 1e-5) << joint.name;
    EXPECT_LT((x_axis - loaded.mesh.bind_pose[j].linear().col(0)).norm(), 1e-5) << joint.name;
  }
  ASSERT_EQ(back->mNumAnimations, 1u);
  const aiAnimation* animation = back->mAnimations[0];
  const int frames = loaded.clip.frame_count();
  EXPECT_EQ(animation->mNumChannels, static_cast<unsigned>(skeleton.size()));
  EXPECT_NEAR(animation->mDuration / animation->mTicksPerSecond, (frames - 1) / loaded.clip.fps, 1e-4);
  for (unsigned c = 0; c < animation->mNumChannels; ++c) {
    const aiNodeAnim* channel = animation->mChannels[c];
    ASSERT_EQ(channel->mNumRotationKeys, static_cast<unsigned>(frames)) << channel->mNodeName.C_Str();
    ASSERT_EQ(channel->mNumPositionKeys, static_cast<unsigned>(frames)) << channel->mNodeName.C_Str();
    for (int i = 0; i < frames; ++i)
      ASSERT_NEAR(channel->mRotationKeys[i].mTime / animation->mTicksPerSecond, i / loaded.clip.fps, 1e-4);
  }
  for (int frame : {0, frames / 2, frames - 1}) {
    const double error = skinning_error(*back, "walker", loaded, frame);
    EXPECT_LT(error, 1e-4) << "frame " << frame;
    std::printf("%s frame %d: largest skinned vertex error %.3g m\n", label.c_str(), frame, error);
  }
}

TEST(GltfExport, MannequinWalkRoundTripsThroughAssimpAndTheValidator) {
  check_round_trip(load(testing::source_dir() / "assets" / "motion" / "walk_v100_straight.bvh", 60),
                   "mannequin");
}

TEST(GltfExport, BandaiNamcoAndCmuClipsRoundTrip) {
  EUGENE_REQUIRE_SHARED();
  check_round_trip(load(testing::shared_dir() / "mocap" / "cmu" / "35_07.bvh", 60), "cmu");
  check_round_trip(
      load(testing::shared_dir() / "mocap" / "bandai-namco-2" / "dataset-2_walk_active_001.bvh", 60),
      "bandai");
}

using testing::gltf_json;

// Two walkers (one skeleton, so their joint names must not clash), a
// two-part box carried along a turning track, and a room of every primitive.
struct Crowd {
  Loaded walk = load(testing::source_dir() / "assets" / "motion" / "walk_v100_straight.bvh", 300);
  mocap::Clip shifted = walk.clip;
  ExportScene scene;

  Crowd() {
    for (mocap::Pose& pose : shifted.frames) pose.translations[0] += Vec3(0.0, 1.2, 0.0);
    scene.name = "crowd";
    scene.fps = walk.clip.fps;
    scene.generator = "eugene test";
    scene.scene_hash = "0123abcd";
    scene.seed = 42;
    scene.actors.push_back(actor("alice", walk));
    scene.actors.push_back({"bob", &walk.clip.skeleton, &shifted, walk.mesh});
    ExportObject object;
    object.name = "crate";
    object.parts.push_back(
        {"lid", scenes::Box{Vec3(0.3, 0.2, 0.02)}, Transform(Eigen::Translation3d(0, 0, 0.2))});
    object.parts.push_back({"drum", scenes::Cylinder{0.15, 0.35}, Transform::Identity()});
    for (int i = 0; i < walk.clip.frame_count(); ++i)
      object.track.push_back(Eigen::Translation3d(0.04 * i, 0.6, 1.0) *
                             Eigen::AngleAxisd(0.02 * i, Vec3::UnitZ()));
    scene.object = object;
    scene.environment.push_back(
        {"floor", scenes::Box{Vec3(5, 5, 0.05)}, Transform(Eigen::Translation3d(0, 0, -0.05))});
    scene.environment.push_back(
        {"pillar", scenes::Cylinder{0.2, 2.5}, Transform(Eigen::Translation3d(3, -1, 1.25))});
    scene.environment.push_back({"ball", scenes::Sphere{0.3}, Transform(Eigen::Translation3d(-2, 2, 0.3))});
    scene.environment.push_back(
        {"bollard", scenes::Capsule{0.1, 0.6}, Transform(Eigen::Translation3d(-2, -2, 0.4))});
    scenes::TriangleMesh ramp;
    ramp.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0.4}, {2, 2, 2}};
    ramp.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}, {4, 4, 4}};  // the last has no area
    scene.environment.push_back({"ramp", ramp, Transform(Eigen::Translation3d(1, 2, 0))});
    scene.cameras.push_back({"corner", Vec3(-4, -3, 2.5), Vec3(0.5, 0.5, 0.8), core::deg_to_rad(45.0)});
    scene.cameras.push_back({"above", Vec3(0, 0, 9), Vec3(0, 0, 0), core::deg_to_rad(70.0)});
  }
};

// The key times [s] of every animation sampler of a GLB, read from its
// binary chunk.
std::vector<std::vector<float>> animation_key_times(const fs::path& glb, const nlohmann::json& json) {
  const auto bytes = core::read_file(glb, 64u << 20);
  EXPECT_TRUE(bytes.has_value());
  if (!bytes) return {};
  std::uint32_t json_length = 0;
  std::memcpy(&json_length, bytes->data() + 12, 4);
  const std::size_t bin = 20 + json_length + 8;  // the binary chunk's data
  std::vector<std::vector<float>> times;
  for (const nlohmann::json& animation : json["animations"]) {
    for (const nlohmann::json& sampler : animation["samplers"]) {
      const nlohmann::json& accessor = json["accessors"][sampler["input"].get<std::size_t>()];
      const nlohmann::json& view = json["bufferViews"][accessor["bufferView"].get<std::size_t>()];
      const std::size_t offset =
          bin + view.value("byteOffset", std::size_t{0}) + accessor.value("byteOffset", std::size_t{0});
      std::vector<float> keys(accessor["count"].get<std::size_t>());
      EXPECT_LE(offset + 4 * keys.size(), bytes->size());
      if (offset + 4 * keys.size() > bytes->size()) return {};
      std::memcpy(keys.data(), bytes->data() + offset, 4 * keys.size());
      times.push_back(std::move(keys));
    }
  }
  return times;
}

TEST(GltfExport, TwoActorsAnObjectAndTheEnvironmentAreNamedAnimatedAndValid) {
  const Crowd crowd;
  ASSERT_FALSE(crowd.walk.mesh.positions.empty());
  const fs::path dir = testing::temp_dir("gltf-crowd");
  for (const auto& [format, file] :
       {std::pair{GltfFormat::kGlb, "crowd.glb"}, {GltfFormat::kGltf, "crowd.gltf"}}) {
    SCOPED_TRACE(file);
    const fs::path out = dir / file;
    const auto written = write_gltf(crowd.scene, out, format);
    ASSERT_TRUE(written.has_value()) << written.error().what();
    std::printf("%s: %ju bytes\n", file, static_cast<std::uintmax_t>(fs::file_size(out)));
    expect_valid(out);

    const nlohmann::json json = gltf_json(out);
    EXPECT_EQ(json["asset"]["extras"]["generator"], "eugene test");
    EXPECT_EQ(json["asset"]["extras"]["seed"], 42);
    EXPECT_EQ(json["asset"]["extras"]["scene_hash"], "0123abcd");
    // Key times are float32: each is the float nearest its frame's time from
    // above, so a tool that truncates time × fps to frames (Blender's scene
    // range) still ends on the last frame rather than one before it.
    const double fps = crowd.scene.fps;
    const double last = crowd.walk.clip.frame_count() - 1;
    for (const nlohmann::json& animation : json["animations"]) {
      for (const nlohmann::json& sampler : animation["samplers"]) {
        const nlohmann::json& input = json["accessors"][sampler["input"].get<std::size_t>()];
        const float first_time = input["min"][0].get<float>(), last_time = input["max"][0].get<float>();
        EXPECT_EQ(first_time, 0.0f);
        EXPECT_GE(static_cast<double>(last_time) * fps, last);
        EXPECT_LT(static_cast<double>(last_time) * fps, last + 1e-3);
      }
    }
    // And every key, not only the last: of this 241-frame clip at 30 fps the
    // last key's time is exact, while frames 17, 19, 21, ... round below.
    if (format == GltfFormat::kGlb) {
      const auto times = animation_key_times(out, json);
      ASSERT_FALSE(times.empty());
      for (const std::vector<float>& keys : times) {
        for (std::size_t i = 0; i < keys.size(); ++i) {
          ASSERT_GE(static_cast<double>(keys[i]) * fps, static_cast<double>(i)) << "key " << i;
          ASSERT_LT(static_cast<double>(keys[i]) * fps, i + 1e-3) << "key " << i;
        }
      }
    }

#ifdef EUGENE_WITH_RENDERER
    // The cameras come back as they went: eye, view direction, vertical
    // field of view (one looks straight down).
    const auto rendered = render::read_gltf_scene(out);
    ASSERT_TRUE(rendered.has_value()) << rendered.error().what();
    ASSERT_EQ(rendered->cameras.size(), crowd.scene.cameras.size());
    for (std::size_t c = 0; c < crowd.scene.cameras.size(); ++c) {
      const scenes::Camera& sent = crowd.scene.cameras[c];
      const scenes::Camera& back = rendered->cameras[c];
      EXPECT_EQ(back.name, sent.name);
      EXPECT_LT((back.eye - sent.eye).norm(), 1e-5) << sent.name;
      EXPECT_LT(((back.target - back.eye).normalized() - (sent.target - sent.eye).normalized()).norm(), 1e-5)
          << sent.name;
      EXPECT_NEAR(back.fov, sent.fov, 1e-6) << sent.name;
    }
#endif

    // A skin per actor, of that actor's joints only, so that importers make
    // one armature per actor.
    ASSERT_EQ(json["skins"].size(), 2u);
    std::set<std::size_t> skins_used;
    for (const nlohmann::json& node : json["nodes"]) {
      if (!node.contains("skin")) continue;
      const std::string body = node["name"];
      const std::string actor = body.substr(0, body.find(':'));
      const nlohmann::json& skin = json["skins"][node["skin"].get<std::size_t>()];
      skins_used.insert(node["skin"].get<std::size_t>());
      EXPECT_EQ(skin["joints"].size(), crowd.walk.clip.skeleton.joints.size()) << body;
      for (const nlohmann::json& joint : skin["joints"])
        EXPECT_TRUE(
            json["nodes"][joint.get<std::size_t>()]["name"].get<std::string>().starts_with(actor + ":"))
            << body;
    }
    EXPECT_EQ(skins_used.size(), 2u);

    Assimp::Importer importer;
    const aiScene* back = import(importer, out);
    ASSERT_NE(back, nullptr);
    for (const char* name :
         {"crowd", "alice", "bob", "alice:pelvis", "bob:pelvis", "alice:body", "bob:body", "crate",
          "crate:lid", "crate:drum", "environment", "floor", "pillar", "ball", "bollard", "ramp"})
      EXPECT_NE(find_node(back->mRootNode, name), nullptr) << name;
    // The crate's world pose at the middle frame, back in Eugene's frame.
    const int middle = crowd.walk.clip.frame_count() / 2;
    const aiMatrix4x4 crate = posed_nodes(*back, middle).at("crate");
    const Transform expected = crowd.scene.object->track[middle];
    const Vec3 origin = to_eugene(crate * aiVector3D(0, 0, 0));
    const Vec3 x_axis = to_eugene(crate * aiVector3D(1, 0, 0)) - origin;
    EXPECT_LT((origin - expected.translation()).norm(), 1e-5);
    EXPECT_LT((x_axis - expected.linear().col(0)).norm(), 1e-5);
    // Both walkers skin as Eugene does, the second 1.2 m to the side.
    Loaded bob = crowd.walk;
    bob.clip = crowd.shifted;
    EXPECT_LT(skinning_error(*back, "alice", crowd.walk, middle), 1e-4);
    EXPECT_LT(skinning_error(*back, "bob", bob, middle), 1e-4);
  }
  EXPECT_TRUE(fs::exists(dir / "crowd.bin"));
}

TEST(GltfExport, AFailedWriteLeavesNoFileAndKeepsAnOldOne) {
  Crowd crowd;
  ASSERT_FALSE(crowd.walk.mesh.positions.empty());
  crowd.scene.actors.resize(1);
  const fs::path dir = testing::temp_dir("gltf-fail");
  // A folder that cannot exist: its parent is a file.
  ASSERT_TRUE(core::write_file_atomic(dir / "plain-file", "x").has_value());
  const fs::path impossible = dir / "plain-file" / "scene.glb";
  const auto refused = write_gltf(crowd.scene, impossible, GltfFormat::kGlb);
  ASSERT_FALSE(refused.has_value());
  EXPECT_EQ(refused.error().code, core::ErrorCode::kCannotWrite);
  EXPECT_NE(refused.error().what().find("scene.glb"), std::string::npos) << refused.error().what();
  EXPECT_FALSE(fs::exists(impossible));

  // An inconsistent description changes nothing on disk.
  const fs::path out = dir / "scene.glb";
  ASSERT_TRUE(write_gltf(crowd.scene, out, GltfFormat::kGlb).has_value());
  const auto before = core::read_file(out, 64u << 20);
  crowd.scene.actors.push_back(crowd.scene.actors.front());  // the same name twice
  const auto clash = write_gltf(crowd.scene, out, GltfFormat::kGlb);
  ASSERT_FALSE(clash.has_value());
  EXPECT_EQ(clash.error().code, core::ErrorCode::kInternal);
  EXPECT_NE(clash.error().message.find("twice"), std::string::npos) << clash.error().message;
  EXPECT_EQ(core::read_file(out, 64u << 20).value(), before.value());
  // Nothing but the two files is left in the folder (no temporaries).
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 2);
}

TEST(GltfExport, TheSameSceneGivesTheSameBytes) {
  const Crowd crowd;
  const fs::path dir = testing::temp_dir("gltf-determinism");
  ASSERT_TRUE(write_gltf(crowd.scene, dir / "a.glb", GltfFormat::kGlb).has_value());
  ASSERT_TRUE(write_gltf(crowd.scene, dir / "b.glb", GltfFormat::kGlb).has_value());
  EXPECT_EQ(core::read_file(dir / "a.glb", 64u << 20).value(),
            core::read_file(dir / "b.glb", 64u << 20).value());
}

}  // namespace
}  // namespace eugene::exporters
