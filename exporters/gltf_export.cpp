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

#include "exporters/gltf_files.h"
#include "exporters/tessellate.h"

namespace eugene::exporters {
namespace {

namespace fs = std::filesystem;
using core::Mat3;
using core::Quat;
using core::Transform;
using core::Vec3;

// Eugene (Z up) -> glTF (Y up): (x, y, z) -> (x, z, -y).
const Mat3& to_gltf() {
  static const Mat3 c = (Mat3() << 1, 0, 0, 0, 0, 1, 0, -1, 0).finished();
  return c;
}

aiVector3D point(const Vec3& p) {
  const Vec3 q = to_gltf() * p;
  return {static_cast<ai_real>(q.x()), static_cast<ai_real>(q.y()), static_cast<ai_real>(q.z())};
}

// C T C^-1 as assimp's row-major matrix.
aiMatrix4x4 matrix(const Transform& t) {
  Transform c = Transform::Identity();
  c.linear() = to_gltf();
  const Eigen::Matrix4d m = (c * t * c.inverse()).matrix();
  aiMatrix4x4 out;
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) out[r][k] = static_cast<ai_real>(m(r, k));
  return out;
}

Quat rotation(const Quat& q) {
  return Quat(to_gltf() * q.toRotationMatrix() * to_gltf().transpose()).normalized();
}

aiNode* make_node(const std::string& name, const aiMatrix4x4& transform = aiMatrix4x4()) {
  auto* node = new aiNode(name);
  node->mTransformation = transform;
  return node;
}

void adopt(aiNode* parent, const std::vector<aiNode*>& children) {
  if (children.empty()) return;
  parent->mNumChildren = static_cast<unsigned>(children.size());
  parent->mChildren = new aiNode*[children.size()];
  for (std::size_t i = 0; i < children.size(); ++i) {
    parent->mChildren[i] = children[i];
    children[i]->mParent = parent;
  }
}

struct Colour {
  float r, g, b;
};

// Owns the parts of the aiScene until they are handed over to it.
class SceneBuilder {
 public:
  unsigned material(const std::string& name, Colour colour) {
    auto* m = new aiMaterial();
    const aiString ai_name(name);
    m->AddProperty(&ai_name, AI_MATKEY_NAME);
    const aiColor4D base(colour.r, colour.g, colour.b, 1.0f);
    m->AddProperty(&base, 1, AI_MATKEY_BASE_COLOR);
    m->AddProperty(&base, 1, AI_MATKEY_COLOR_DIFFUSE);
    const float metallic = 0.0f, roughness = 0.8f;
    m->AddProperty(&metallic, 1, AI_MATKEY_METALLIC_FACTOR);
    m->AddProperty(&roughness, 1, AI_MATKEY_ROUGHNESS_FACTOR);
    materials_.push_back(m);
    return static_cast<unsigned>(materials_.size() - 1);
  }

  // A static mesh [m, its node's frame]; returns its index, or -1 when empty.
  int mesh(const std::string& name, const ShapeMesh& shape, unsigned material) {
    if (shape.triangles.empty()) return -1;
    aiMesh* m = new_mesh(name, shape.positions, shape.normals, shape.triangles, material);
    return add(m);
  }

  // The actor's body, skinned to its "<actor>:<joint>" nodes.
  int body(const std::string& name, const std::string& actor, const mocap::Skeleton& skeleton,
           const BodyMesh& body, unsigned material) {
    aiMesh* m = new_mesh(name, body.positions, body.normals, body.triangles, material);
    std::vector<std::vector<aiVertexWeight>> weights(skeleton.joints.size());
    for (std::size_t v = 0; v < body.influences.size(); ++v) {
      // In float the weights must still sum to 1 (the validator checks):
      // the heaviest takes the rounding.
      float rest = 1.0f;
      for (int k = 1; k < kMaxInfluences; ++k) rest -= static_cast<float>(body.influences[v][k].weight);
      for (int k = 0; k < kMaxInfluences; ++k) {
        const Influence& influence = body.influences[v][k];
        const float w = k == 0 ? rest : static_cast<float>(influence.weight);
        if (w > 0.0f) weights[influence.joint].push_back({static_cast<unsigned>(v), w});
      }
    }
    // Every joint is a bone, weighted or not: assimp takes the first node above
    // the first joint that is no bone for the skin's root, so a joint without
    // weights in the middle of the chain would cut the skeleton.
    m->mNumBones = static_cast<unsigned>(skeleton.joints.size());
    m->mBones = new aiBone*[m->mNumBones];
    for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
      auto* bone = new aiBone();
      bone->mName = aiString(actor + ":" + skeleton.joints[j].name);
      bone->mOffsetMatrix = matrix(body.bind_pose[j].inverse());
      bone->mNumWeights = static_cast<unsigned>(weights[j].size());
      if (!weights[j].empty()) {
        bone->mWeights = new aiVertexWeight[weights[j].size()];
        std::copy(weights[j].begin(), weights[j].end(), bone->mWeights);
      }
      m->mBones[j] = bone;
    }
    return add(m);
  }

  // [s] the smallest float32 time whose frame (time × fps) is at least `frame`.
  static double key_time(unsigned frame, double fps) {
    float time = static_cast<float>(frame / fps);
    while (static_cast<double>(time) * fps < frame)
      time = std::nextafter(time, std::numeric_limits<float>::max());
    return time;
  }

  void channel(const std::string& node, const std::vector<Transform>& local) {
    auto* c = new aiNodeAnim();
    c->mNodeName = aiString(node);
    const auto n = static_cast<unsigned>(local.size());
    c->mNumPositionKeys = c->mNumRotationKeys = n;
    c->mPositionKeys = new aiVectorKey[n];
    c->mRotationKeys = new aiQuatKey[n];
    Quat previous = Quat::Identity();
    for (unsigned i = 0; i < n; ++i) {
      // Ticks are frames here; finish() turns them into seconds.
      c->mPositionKeys[i] = aiVectorKey(i, point(local[i].translation()));
      Quat q = rotation(Quat(local[i].rotation()));
      if (i > 0 && q.dot(previous) < 0.0) q.coeffs() = -q.coeffs();  // no sign flips between keys
      previous = q;
      c->mRotationKeys[i] =
          aiQuatKey(i, aiQuaternion(static_cast<ai_real>(q.w()), static_cast<ai_real>(q.x()),
                                    static_cast<ai_real>(q.y()), static_cast<ai_real>(q.z())));
    }
    c->mPreState = c->mPostState = aiAnimBehaviour_CONSTANT;
    channels_.push_back(c);
    frames_ = std::max(frames_, n);
  }

  std::unique_ptr<aiScene> finish(aiNode* root, const std::string& animation, double fps) {
    auto scene = std::make_unique<aiScene>();
    scene->mRootNode = root;
    hand_over(scene->mMeshes, scene->mNumMeshes, meshes_);
    hand_over(scene->mMaterials, scene->mNumMaterials, materials_);
    if (!channels_.empty()) {
      auto* a = new aiAnimation();
      a->mName = aiString(animation);
      // Keys in seconds, each the float nearest its frame's time from above:
      // glTF stores times as float32, and 254 / 30 rounded to nearest is
      // frame 253.99998, which tools that truncate frames (Blender's scene
      // range) turn into 253, dropping the last frame.
      a->mTicksPerSecond = 1.0;
      for (aiNodeAnim* c : channels_) {
        for (unsigned i = 0; i < c->mNumPositionKeys; ++i) c->mPositionKeys[i].mTime = key_time(i, fps);
        for (unsigned i = 0; i < c->mNumRotationKeys; ++i) c->mRotationKeys[i].mTime = key_time(i, fps);
      }
      a->mDuration = key_time(frames_ > 0 ? frames_ - 1 : 0, fps);
      hand_over(a->mChannels, a->mNumChannels, channels_);
      std::vector<aiAnimation*> animations{a};
      hand_over(scene->mAnimations, scene->mNumAnimations, animations);
    }
    return scene;
  }

  ~SceneBuilder() {
    for (aiMesh* m : meshes_) delete m;
    for (aiMaterial* m : materials_) delete m;
    for (aiNodeAnim* c : channels_) delete c;
  }

 private:
  template <class T>
  static void hand_over(T**& array, unsigned& count, std::vector<T*>& items) {
    count = static_cast<unsigned>(items.size());
    array = new T*[items.size()];
    std::copy(items.begin(), items.end(), array);
    items.clear();
  }

  static aiMesh* new_mesh(const std::string& name, const std::vector<Vec3>& positions,
                          const std::vector<Vec3>& normals,
                          const std::vector<std::array<std::uint32_t, 3>>& triangles, unsigned material) {
    auto* m = new aiMesh();
    m->mName = aiString(name);
    m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    m->mMaterialIndex = material;
    m->mNumVertices = static_cast<unsigned>(positions.size());
    m->mVertices = new aiVector3D[positions.size()];
    m->mNormals = new aiVector3D[positions.size()];
    for (std::size_t i = 0; i < positions.size(); ++i) {
      m->mVertices[i] = point(positions[i]);
      m->mNormals[i] = point(normals[i]);
    }
    m->mNumFaces = static_cast<unsigned>(triangles.size());
    m->mFaces = new aiFace[triangles.size()];
    for (std::size_t f = 0; f < triangles.size(); ++f) {
      m->mFaces[f].mNumIndices = 3;
      m->mFaces[f].mIndices = new unsigned[3]{triangles[f][0], triangles[f][1], triangles[f][2]};
    }
    return m;
  }

  int add(aiMesh* m) {
    meshes_.push_back(m);
    return static_cast<int>(meshes_.size() - 1);
  }

  std::vector<aiMesh*> meshes_;
  std::vector<aiMaterial*> materials_;
  std::vector<aiNodeAnim*> channels_;
  unsigned frames_ = 0;
};

void attach_mesh(aiNode* node, int mesh) {
  if (mesh < 0) return;
  node->mNumMeshes = 1;
  node->mMeshes = new unsigned[1]{static_cast<unsigned>(mesh)};
}

Transform local_transform(const mocap::Pose& pose, int joint) {
  Transform t = Transform::Identity();
  t.translation() = pose.translations[joint];
  t.linear() = pose.rotations[joint].normalized().toRotationMatrix();
  return t;
}

// Why the description cannot be exported, or empty.
std::string check(const ExportScene& scene) {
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

}  // namespace

core::Result<void> write_gltf(const ExportScene& scene, const fs::path& out, GltfFormat format) {
  if (const std::string reason = check(scene); !reason.empty())
    return core::fail(core::ErrorCode::kInternal, "cannot export: " + reason, out.string());
  try {
    const std::unique_ptr<aiScene> ai = build(scene);
    auto blobs = run_assimp(*ai, format, out.string());
    if (!blobs) return std::unexpected(blobs.error());
    if (blobs->empty() || !blobs->front().name.empty() || blobs->size() > 2)
      return core::fail(core::ErrorCode::kInternal, "assimp wrote an unexpected glTF layout", out.string());
    GltfAdditions additions{scene.generator, scene.scene_hash, scene.seed, {}};
    for (const scenes::Camera& camera : scene.cameras) additions.cameras.push_back(camera_node(camera));
    return write_gltf_files(blobs->front().bytes, blobs->size() == 2 ? &(*blobs)[1].bytes : nullptr, format,
                            additions, out);
  } catch (const std::exception& e) {
    // assimp throws on internal failures; nlohmann on names that are not UTF-8.
    return core::fail(core::ErrorCode::kInternal, std::string("glTF export failed: ") + e.what(),
                      out.string());
  }
}

}  // namespace eugene::exporters
