#pragma once
// What assimp 5.2's glTF2 writer leaves undone, for gltf_export.cpp: the
// metadata in asset.extras, cameras, nodes' small offsets, a skin per actor, no extension declared
// that nothing uses, no uninitialised bytes in the buffer, and atomic files.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "exporters/gltf_export.h"

namespace eugene::exporters {

// A camera node in glTF's frame (Y up; the camera looks down its -Z, +Y up).
struct GltfCamera {
  std::string name;                   // the node's
  std::array<double, 3> translation;  // [m, glTF]
  std::array<double, 4> rotation;     // quaternion x, y, z, w
  double yfov = 0.0;                  // [rad] vertical
};

// A node's own transform in glTF's frame. assimp 5.2 writes none for a
// transform within 1e-2 of identity in every entry (aiMatrix4x4::IsIdentity's
// epsilon), which drops offsets under a centimetre: every node's is written
// again from these.
struct GltfNodePose {
  std::string name;
  std::array<double, 3> translation;  // [m, glTF]
  std::array<double, 4> rotation;     // quaternion x, y, z, w
};

// What assimp cannot write itself.
struct GltfAdditions {
  std::string generator, scene_hash;
  std::uint64_t seed = 0;
  std::vector<GltfCamera> cameras;
  std::vector<GltfNodePose> node_poses;
};

// Finishes assimp's output and writes it to `out` through a temporary file:
// `main` is the .glb or the .gltf JSON; `buffer` the .gltf's binary buffer
// (written as "<stem>.bin" beside `out`), null for GLB or a bufferless glTF.
core::Result<void> write_gltf_files(std::string_view main, const std::string* buffer, GltfFormat format,
                                    const GltfAdditions& additions, const std::filesystem::path& out);

}  // namespace eugene::exporters
