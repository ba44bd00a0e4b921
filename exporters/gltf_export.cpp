#include "exporters/gltf_export.h"

#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Exporter.hpp>

#include "exporters/gltf_builder.h"
#include "exporters/gltf_files.h"
#include "exporters/tessellate.h"

namespace eugene::exporters {
namespace {

using namespace gltf_builder;

namespace fs = std::filesystem;
using core::Mat3;
using core::Quat;
using core::Transform;
using core::Vec3;

Transform local_transform(const mocap::Pose& pose, int joint) {
  Transform t = Transform::Identity();
  t.translation() = pose.translations[joint];
  t.linear() = pose.rotations[joint].normalized().toRotationMatrix();
  return t;
}

std::unique_ptr<aiScene> build(const ExportScene& scene) {
  SceneBuilder b;
  std::vector<aiNode*> top;
  const Colour kBodies[] = {
      {0.80f, 0.62f, 0.48f}, {0.45f, 0.58f, 0.78f}, {0.62f, 0.75f, 0.45f}, {0.78f, 0.50f, 0.62f}};
  for (std::size_t a = 0; a < scene.actors.size(); ++a) {
    const ExportActor& actor = scene.actors[a];
    const mocap::Skeleton& skeleton = *actor.skeleton;
    const std::vector<mocap::Pose>& frames = actor.clip->frames;
    aiNode* group = make_node(actor.name);
    std::vector<aiNode*> joints;
    std::vector<std::vector<aiNode*>> children(skeleton.joints.size());
    for (int j = 0; j < skeleton.size(); ++j) {
      const std::string node = actor.name + ":" + skeleton.joints[j].name;
      // The node's own transform is the bind pose, the skeleton the body was
      // fitted in: importers that build a rest pose from the nodes (Blender)
      // then keep the mesh where it was bound. The animation overrides it.
      const int parent = skeleton.joints[j].parent;
      const Transform& bound = actor.mesh.bind_pose[j];
      joints.push_back(
          make_node(node, matrix(parent < 0 ? bound : actor.mesh.bind_pose[parent].inverse() * bound)));
      std::vector<Transform> track;
      track.reserve(frames.size());
      for (const mocap::Pose& pose : frames) track.push_back(local_transform(pose, j));
      b.channel(node, track);
      if (skeleton.joints[j].parent >= 0) children[skeleton.joints[j].parent].push_back(joints.back());
    }
    std::vector<aiNode*> group_children;
    for (int j = 0; j < skeleton.size(); ++j) {
      adopt(joints[j], children[j]);
      if (skeleton.joints[j].parent < 0) group_children.push_back(joints[j]);
    }
    aiNode* body = make_node(actor.name + ":body");
    const unsigned material = b.material(actor.name + ":skin", kBodies[a % std::size(kBodies)]);
    attach_mesh(body, b.body(actor.name + ":body", actor.name, skeleton, actor.mesh, material));
    group_children.push_back(body);
    adopt(group, group_children);
    top.push_back(group);
  }
  for (const ExportRobot& robot : scene.robots) top.push_back(robot_node(b, robot));
  if (scene.object) {
    const ExportObject& object = *scene.object;
    aiNode* node = make_node(object.name, matrix(object.track.front()));
    b.channel(object.name, object.track);
    const unsigned material = b.material(object.name, {0.72f, 0.52f, 0.30f});
    std::vector<aiNode*> parts;
    for (const scenes::Body& part : object.parts) {
      const std::string name = object.name + ":" + part.name;
      parts.push_back(make_node(name, matrix(part.pose)));
      attach_mesh(parts.back(), b.mesh(name, tessellate(part.shape), material));
    }
    adopt(node, parts);
    top.push_back(node);
  }
  if (!scene.environment.empty()) {
    aiNode* group = make_node("environment");
    const unsigned material = b.material("environment", {0.70f, 0.70f, 0.68f});
    std::vector<aiNode*> bodies;
    for (const scenes::Body& body : scene.environment) {
      bodies.push_back(make_node(body.name, matrix(body.pose)));
      attach_mesh(bodies.back(), b.mesh(body.name, tessellate(body.shape), material));
    }
    adopt(group, bodies);
    top.push_back(group);
  }
  aiNode* root = make_node(scene.name);
  adopt(root, top);
  // assimp 5.2 throws (and reports no error) when the animation is named like a node.
  return b.finish(root, scene.name + ":animation", scene.fps);
}

// The camera's node: at the eye, its -Z toward the target and its +Y as
// near the world's up as the view allows.
GltfCamera camera_node(const scenes::Camera& camera) {
  const Vec3 forward = (to_gltf() * (camera.target - camera.eye)).normalized();
  Vec3 right = forward.cross(Vec3::UnitY());
  if (right.norm() < 1e-9) right = Vec3::UnitX();  // looking straight up or down
  right.normalize();
  const Vec3 back = -forward;  // the camera's +Z
  Mat3 axes;
  axes.col(0) = right;
  axes.col(1) = back.cross(right);
  axes.col(2) = back;
  const Quat q = Quat(axes).normalized();
  const Vec3 eye = to_gltf() * camera.eye;
  return {camera.name, {eye.x(), eye.y(), eye.z()}, {q.x(), q.y(), q.z(), q.w()}, camera.fov};
}

struct Blob {
  std::string name;  // "" for the main file, else the extension of a side file ("bin")
  std::string bytes;
};

core::Result<std::vector<Blob>> run_assimp(const aiScene& scene, GltfFormat format, const std::string& out) {
  Assimp::Exporter exporter;
  // Always limit weights: assimp's writer silently drops a fifth influence
  // without renormalising (DESIGN §6).
  const aiExportDataBlob* blob = exporter.ExportToBlob(&scene, format == GltfFormat::kGlb ? "glb2" : "gltf2",
                                                       aiProcess_LimitBoneWeights);
  if (blob == nullptr)
    return core::fail(core::ErrorCode::kInternal,
                      std::string("assimp glTF export failed: ") + exporter.GetErrorString(), out);
  std::vector<Blob> blobs;
  for (; blob != nullptr; blob = blob->next)
    blobs.push_back({blob->name.C_Str(), std::string(static_cast<const char*>(blob->data), blob->size)});
  return blobs;
}

// Each node's transform as built [glTF frame], for restore_node_poses.
void collect_node_poses(const aiNode& node, std::vector<GltfNodePose>& poses) {
  aiVector3D scaling, position;
  aiQuaternion rotation;
  node.mTransformation.Decompose(scaling, rotation, position);
  poses.push_back({node.mName.C_Str(),
                   {position.x, position.y, position.z},
                   {rotation.x, rotation.y, rotation.z, rotation.w}});
  for (unsigned i = 0; i < node.mNumChildren; ++i) collect_node_poses(*node.mChildren[i], poses);
}

}  // namespace

std::string export_problem(const ExportScene& scene) {
  if (!(scene.fps > 0.0) || !std::isfinite(scene.fps)) return "the frame rate must be positive";
  std::set<std::string> names{scene.name, scene.name + ":animation", "environment"};
  std::string clash;
  const auto name = [&](const std::string& n) {
    if (n.empty()) clash = "an empty name";
    if (!names.insert(n).second && clash.empty()) clash = "the name '" + n + "' twice";
  };
  for (const ExportActor& actor : scene.actors) {
    name(actor.name);
    name(actor.name + ":body");
    if (actor.skeleton == nullptr || actor.clip == nullptr)
      return "actor '" + actor.name + "' has no skeleton or clip";
    const mocap::Skeleton& s = *actor.skeleton;
    for (const mocap::Joint& joint : s.joints) name(actor.name + ":" + joint.name);
    if (actor.clip->frames.empty()) return "actor '" + actor.name + "' has no frames";
    if (std::abs(actor.clip->fps - scene.fps) > 1e-9 * scene.fps)
      return "actor '" + actor.name + "' is at " + std::to_string(actor.clip->fps) + " fps, the scene at " +
             std::to_string(scene.fps);
    for (const mocap::Pose& pose : actor.clip->frames) {
      if (pose.translations.size() != s.joints.size() || pose.rotations.size() != s.joints.size())
        return "actor '" + actor.name + "' has frames of another skeleton";
      for (std::size_t j = 0; j < s.joints.size(); ++j)
        if (!pose.translations[j].allFinite() || !pose.rotations[j].coeffs().allFinite())
          return "actor '" + actor.name + "' has a non-finite pose";
    }
    const BodyMesh& m = actor.mesh;
    if (m.bind_pose.size() != s.joints.size() || m.influences.size() != m.positions.size() ||
        m.normals.size() != m.positions.size())
      return "actor '" + actor.name + "' has a body of another skeleton";
    for (const auto& influences : m.influences)
      for (const Influence& i : influences)
        if (i.joint < 0 || i.joint >= s.size())
          return "actor '" + actor.name + "' has a body of another skeleton";
  }
  for (const ExportRobot& robot : scene.robots) {
    if (const std::string reason = check_robot(robot, name); !reason.empty()) return reason;
  }
  if (scene.object) {
    name(scene.object->name);
    for (const scenes::Body& part : scene.object->parts) {
      name(scene.object->name + ":" + part.name);
      if (const auto reason = scenes::validate(part.shape)) return "part '" + part.name + "': " + *reason;
    }
    if (scene.object->track.empty()) return "object '" + scene.object->name + "' has no track";
    for (const Transform& t : scene.object->track)
      if (!t.matrix().allFinite()) return "object '" + scene.object->name + "' has a non-finite pose";
  }
  for (const scenes::Body& body : scene.environment) {
    name(body.name);
    if (const auto reason = scenes::validate(body.shape)) return "body '" + body.name + "': " + *reason;
  }
  for (const scenes::Camera& camera : scene.cameras) {
    name(camera.name);
    if (!camera.eye.allFinite() || !camera.target.allFinite() || (camera.target - camera.eye).norm() < 1e-9 ||
        !(camera.fov > 0.0 && camera.fov < core::kPi))
      return "camera '" + camera.name + "' has no view (eye, target, field of view)";
  }
  if (!clash.empty()) return "the scene has " + clash;
  return {};
}

core::Result<void> write_gltf(const ExportScene& scene, const fs::path& out, GltfFormat format) {
  if (const std::string reason = export_problem(scene); !reason.empty())
    return core::fail(core::ErrorCode::kInternal, "cannot export: " + reason, out.string());
  try {
    const std::unique_ptr<aiScene> ai = build(scene);
    auto blobs = run_assimp(*ai, format, out.string());
    if (!blobs) return std::unexpected(blobs.error());
    if (blobs->empty() || !blobs->front().name.empty() || blobs->size() > 2)
      return core::fail(core::ErrorCode::kInternal, "assimp wrote an unexpected glTF layout", out.string());
    GltfAdditions additions{scene.generator, scene.scene_hash, scene.seed, {}, {}};
    for (const scenes::Camera& camera : scene.cameras) additions.cameras.push_back(camera_node(camera));
    collect_node_poses(*ai->mRootNode, additions.node_poses);
    return write_gltf_files(blobs->front().bytes, blobs->size() == 2 ? &(*blobs)[1].bytes : nullptr, format,
                            additions, out);
  } catch (const std::exception& e) {
    // assimp throws on internal failures; nlohmann on names that are not UTF-8.
    return core::fail(core::ErrorCode::kInternal, std::string("glTF export failed: ") + e.what(),
                      out.string());
  }
}

}  // namespace eugene::exporters
