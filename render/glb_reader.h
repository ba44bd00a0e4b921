#pragma once
// Reads a glTF 2.0 file (.glb, or .gltf with its buffers) back into a
// RenderScene through assimp, so `eugene render` draws exactly what a run
// exported: skinned meshes posed from their bones' animated nodes (each
// vertex by sum weight * world(bone) * inverse bind * vertex, the skinned
// node's own transform ignored as glTF requires), meshes under an animated
// node as rigid tracks, the rest static. Coordinates go back from glTF's Y up
// to Eugene's Z up: a file point (x, y, z) is (x, -z, y) [m, world].
//
// Meshes without normals get smooth ones (assimp's GenSmoothNormals).
// Materials: skinned meshes are actors, meshes moved by an animation are the
// object, static meshes the environment (a node named "floor" the floor).
// Timing: the first animation is sampled at frame / fps [s]; fps is the
// given one or, when absent, the inverse of the smallest key spacing (one key
// per frame, as Eugene writes them), rounded to 1e-3 frames/s.

#include <filesystem>
#include <optional>

#include "core/error.h"
#include "render/render_scene.h"

namespace eugene::render {

// kMissingInput when unreadable, kBadInput (naming the file) when it is not a
// glTF file assimp accepts or its skin refers to missing nodes.
core::Result<RenderScene> read_gltf_scene(const std::filesystem::path& path,
                                          std::optional<double> fps = std::nullopt);

}  // namespace eugene::render
