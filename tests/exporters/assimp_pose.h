#pragma once
// Posing a scene that assimp re-imported, for the round-trip tests of the
// GLB and FBX exporters: a node by name, every node's world transform at one
// key of the first animation, a mesh's skinned vertices, and Eugene's body
// vertices found again by rest position and normal.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <assimp/scene.h>

#include "exporters/body_mesh.h"

namespace eugene::exporters::assimp_testing {

inline const aiNode* find_node(const aiNode* node, const std::string& name) {
  if (name == node->mName.C_Str()) return node;
  for (unsigned i = 0; i < node->mNumChildren; ++i)
    if (const aiNode* found = find_node(node->mChildren[i], name)) return found;
  return nullptr;
}

// Every node's world transform [file units and frame] at key `frame` of the
// first animation; channels without scaling keys (glTF) are unscaled.
inline std::map<std::string, aiMatrix4x4> posed_nodes(const aiScene& scene, unsigned frame) {
  std::map<std::string, const aiNodeAnim*> channels;
  for (unsigned c = 0; c < scene.mAnimations[0]->mNumChannels; ++c)
    channels[scene.mAnimations[0]->mChannels[c]->mNodeName.C_Str()] = scene.mAnimations[0]->mChannels[c];
  std::map<std::string, aiMatrix4x4> world;
  const auto walk = [&](const auto& self, const aiNode* node, const aiMatrix4x4& parent) -> void {
    aiMatrix4x4 local = node->mTransformation;
    if (const auto it = channels.find(node->mName.C_Str()); it != channels.end()) {
      const aiNodeAnim* c = it->second;
      const aiVector3D scale = c->mNumScalingKeys
                                   ? c->mScalingKeys[std::min(frame, c->mNumScalingKeys - 1)].mValue
                                   : aiVector3D(1, 1, 1);
      local = aiMatrix4x4(scale, c->mRotationKeys[std::min(frame, c->mNumRotationKeys - 1)].mValue,
                          c->mPositionKeys[std::min(frame, c->mNumPositionKeys - 1)].mValue);
    }
    world[node->mName.C_Str()] = parent * local;
    for (unsigned i = 0; i < node->mNumChildren; ++i)
      self(self, node->mChildren[i], world[node->mName.C_Str()]);
  };
  walk(walk, scene.mRootNode, aiMatrix4x4());
  return world;
}

// `mesh`'s vertices skinned by `world` (posed_nodes) [file units and frame].
inline std::vector<aiVector3D> skinned_vertices(const aiMesh& mesh,
                                                const std::map<std::string, aiMatrix4x4>& world) {
  std::vector<aiVector3D> posed(mesh.mNumVertices, aiVector3D(0, 0, 0));
  for (unsigned b = 0; b < mesh.mNumBones; ++b) {
    const aiBone* bone = mesh.mBones[b];
    const aiMatrix4x4 skin = world.at(bone->mName.C_Str()) * bone->mOffsetMatrix;
    for (unsigned w = 0; w < bone->mNumWeights; ++w)
      posed[bone->mWeights[w].mVertexId] +=
          bone->mWeights[w].mWeight * (skin * mesh.mVertices[bone->mWeights[w].mVertexId]);
  }
  return posed;
}

// Eugene's body vertices by 0.1 mm cells of their rest position [m, Eugene
// world], to pair a file's vertices with them.
class BodyVertices {
 public:
  using Cell = std::array<long, 3>;

  explicit BodyVertices(const BodyMesh& body) : body_(&body) {
    for (std::size_t i = 0; i < body.positions.size(); ++i) grid_[cell(body.positions[i])].push_back(i);
  }

  static Cell cell(const core::Vec3& p) {
    return {std::lround(p.x() * 1e4), std::lround(p.y() * 1e4), std::lround(p.z() * 1e4)};
  }

  // The body vertex within `tolerance` [m] of `rest` whose normal is nearest
  // `normal` (tubes touch at joints: the normal tells coinciding vertices
  // apart), or SIZE_MAX.
  std::size_t find(const core::Vec3& rest, const core::Vec3& normal, double tolerance) const {
    std::size_t best = SIZE_MAX;
    double best_normal = 1e9;
    const Cell c = cell(rest);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz)
          if (const auto it = grid_.find({c[0] + dx, c[1] + dy, c[2] + dz}); it != grid_.end())
            for (std::size_t i : it->second)
              if (const double d = (body_->normals[i] - normal).norm();
                  (body_->positions[i] - rest).norm() < tolerance && d < best_normal) {
                best = i;
                best_normal = d;
              }
    return best;
  }

 private:
  const BodyMesh* body_;
  std::map<Cell, std::vector<std::size_t>> grid_;
};

}  // namespace eugene::exporters::assimp_testing
