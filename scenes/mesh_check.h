#pragma once
// The cheap structural facts of a mesh file, checked before assimp sees it
// (DESIGN §6): assimp 5.2.5 recurses over nesting, trusts declared counts and
// follows references anywhere, so a 100-byte file can crash it, spin it or
// make it allocate gigabytes. What is checked, per format:
//   glTF/GLB  the GLB header and chunk lengths against the file size; JSON
//             nesting depth before parsing; the node graph (indices, one
//             parent each, no cycle, depth); accessor, buffer-view and buffer
//             sizes against each other and against the data there is; buffer
//             and image URIs inside the file's folder; the triangles every
//             node instance would expand to.
//   COLLADA   element nesting depth; no DTD (entity expansion); count and
//             stride attributes non-negative and within the file size;
//             <unit meter> positive and finite; the node graph (nesting and
//             <instance_node>) acyclic, shallow, and not expanding to more
//             instances than allowed.
//   PLY       a header ending in end_header within its size limit; element
//             counts whose smallest encoding fits in the file.
//   STL       a binary triangle count that matches the file size.
//   OBJ       nothing structural (line-based; references go through the
//             import's folder-bound file access).

#include <cstddef>
#include <filesystem>
#include <string_view>

#include "core/error.h"

namespace eugene::scenes {

struct MeshCheckLimits {
  int max_json_nesting = 64;                // glTF JSON levels (real files use under 10)
  int max_xml_nesting = 512;                // COLLADA elements (skeletons nest their nodes)
  int max_node_depth = 256;                 // node hierarchy, instancing included
  std::size_t max_nodes = 100'000;          // nodes, or COLLADA node instances once expanded
  std::size_t max_triangles = 2'000'000;    // glTF: every instance of every mesh
  std::size_t max_header_bytes = 64 << 10;  // PLY
};

// kBadInput naming `path` with the first fact that does not hold (the reason
// alone: callers say what they were doing); `bytes` is
// the whole file. The format is taken from the extension (.gltf .glb .dae
// .ply .stl .obj); referenced files are looked up beside `path`.
core::Result<void> check_mesh_file(const std::filesystem::path& path, std::string_view bytes,
                                   const MeshCheckLimits& limits = {});

// Whether `reference`, as a file names it, stays inside `folder` (relative,
// no escaping "..", no scheme but data:); the lexical test every import's
// file access also applies.
bool reference_inside(std::string_view reference);

}  // namespace eugene::scenes
