#pragma once
// Triangle meshes from files through assimp, restricted to the formats Eugene
// needs (OBJ, STL, PLY, glTF/GLB, COLLADA): assimp importers have a history of
// memory bugs, so every other importer is removed, every file assimp opens is
// size-capped, and the result is checked again here (DESIGN §6).

#include <cstdint>
#include <filesystem>
#include <string>

#include "core/error.h"
#include "scenes/shapes.h"

namespace eugene::scenes {

// The file's up axis. Eugene's world is Z up (DESIGN §3).
enum class MeshUpAxis {
  kAuto,  // Y for glTF/GLB (Y up by spec) and COLLADA (assimp turns every COLLADA
          // file Y up, whatever its <up_axis>), Z for OBJ, STL and PLY (no convention)
  kY,     // rotate +90° about X: file +Y becomes +Z, file +Z becomes -Y
  kZ,     // keep the axes as they are
};

struct MeshImportSettings {
  MeshUpAxis up_axis = MeshUpAxis::kAuto;
  // Multiplies the file's coordinates after its own declared unit (COLLADA
  // <unit meter>, glTF's metres) has been applied; for the unitless OBJ, STL and
  // PLY it is the file unit, e.g. 0.001 for millimetres.
  double metres_per_unit = 1.0;
  // Cap on every file assimp opens (the mesh and any .bin/.mtl it references),
  // checked before reading.
  std::uintmax_t max_file_bytes = std::uintmax_t{256} << 20;
  // Cap on the triangles of the result, counting every instance of a shared
  // mesh before any is expanded; `triangle_cap_note` is added to the refusal.
  std::size_t max_triangles = 2'000'000;
  std::string triangle_cap_note{};
  // Cap on |coordinate| of every vertex of the result [m]: far beyond any
  // building, far below where collision arithmetic overflows.
  double max_coordinate = 1e6;
};

// All the triangles of the file's node hierarchy, each mesh instance placed by
// its node transforms, as one mesh [m, Z up, file's root frame]. Points and
// lines are dropped. kMissingInput when the file is absent; kBadInput (with the
// file name and the reason) for a refused format, an oversized file, a parse
// failure, an index out of range, a non-finite vertex, or no triangles at all.
core::Result<TriangleMesh> import_mesh(const std::filesystem::path& path,
                                       const MeshImportSettings& settings = {});

}  // namespace eugene::scenes
