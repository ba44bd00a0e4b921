#pragma once
// Private to exporters/: the pieces gltf_export.cpp and gltf_robots.cpp build
// an aiScene from (assimp types, like scenes/yaml_fields.h, stay inside the
// module): Eugene's frame to glTF's, nodes, and the builder that owns meshes,
// materials and animation channels until the scene takes them.

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <assimp/material.h>
#include <assimp/scene.h>

#include "core/geometry.h"
#include "exporters/body_mesh.h"
#include "exporters/export_scene.h"
#include "exporters/tessellate.h"

namespace eugene::exporters::gltf_builder {

using core::Mat3;
using core::Quat;
using core::Transform;
using core::Vec3;

// Eugene (Z up) -> glTF (Y up): (x, y, z) -> (x, z, -y).
inline const Mat3& to_gltf() {
  static const Mat3 c = (Mat3() << 1, 0, 0, 0, 0, 1, 0, -1, 0).finished();
  return c;
}

inline aiVector3D point(const Vec3& p) {
  const Vec3 q = to_gltf() * p;
  return {static_cast<ai_real>(q.x()), static_cast<ai_real>(q.y()), static_cast<ai_real>(q.z())};
}

// C T C^-1 as assimp's row-major matrix.
inline aiMatrix4x4 matrix(const Transform& t) {
  Transform c = Transform::Identity();
  c.linear() = to_gltf();
  const Eigen::Matrix4d m = (c * t * c.inverse()).matrix();
  aiMatrix4x4 out;
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) out[r][k] = static_cast<ai_real>(m(r, k));
  return out;
}

inline Quat rotation(const Quat& q) {
  return Quat(to_gltf() * q.toRotationMatrix() * to_gltf().transpose()).normalized();
}

inline aiNode* make_node(const std::string& name, const aiMatrix4x4& transform = aiMatrix4x4()) {
  auto* node = new aiNode(name);
  node->mTransformation = transform;
  return node;
}

inline void adopt(aiNode* parent, const std::vector<aiNode*>& children) {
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

inline void attach_mesh(aiNode* node, int mesh) {
  if (mesh < 0) return;
  node->mNumMeshes = 1;
  node->mMeshes = new unsigned[1]{static_cast<unsigned>(mesh)};
}

// Why a robot cannot be exported, or empty; `name` claims each node name
// (it records a clash).
std::string check_robot(const ExportRobot& robot, const std::function<void(const std::string&)>& name);

// A robot's link nodes, nested by its joints, each animated by its joint's
// position (the root link by the robot's track), with its visual shapes.
aiNode* robot_node(SceneBuilder& b, const ExportRobot& robot);

}  // namespace eugene::exporters::gltf_builder
