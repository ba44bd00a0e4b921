#pragma once
// Posing a scene that assimp re-imported, for the round-trip tests of the
// GLB and FBX exporters: a node by name, and every node's world transform
// at one key of the first animation.

#include <algorithm>
#include <map>
#include <string>

#include <assimp/scene.h>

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

}  // namespace eugene::exporters::assimp_testing
