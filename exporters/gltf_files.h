#pragma once
// What assimp 5.2's glTF2 writer leaves undone, for gltf_export.cpp: the
// metadata in asset.extras, a skin per actor, no extension declared that
// nothing uses, no uninitialised bytes in the buffer, and atomic files.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "core/error.h"
#include "exporters/gltf_export.h"

namespace eugene::exporters {

struct GltfMetadata {
  std::string generator, scene_hash;
  std::uint64_t seed = 0;
};

// Finishes assimp's output and writes it to `out` through a temporary file:
// `main` is the .glb or the .gltf JSON; `buffer` the .gltf's binary buffer
// (written as "<stem>.bin" beside `out`), null for GLB or a bufferless glTF.
core::Result<void> write_gltf_files(std::string_view main, const std::string* buffer, GltfFormat format,
                                    const GltfMetadata& metadata, const std::filesystem::path& out);

}  // namespace eugene::exporters
