#pragma once
// Private to scenes/mesh_check.cpp and its format files: the checker of one
// file and the per-format checks (mesh_check_gltf.cpp, mesh_check_collada.cpp,
// mesh_check.cpp for PLY and STL).

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "core/error.h"
#include "scenes/mesh_check.h"

namespace eugene::scenes::mesh_checks {

// One file being checked: `refuse` makes the error naming it.
struct Check {
  const std::filesystem::path& path;
  const MeshCheckLimits& limits;
  std::size_t file_bytes;

  std::unexpected<core::Error> refuse(const std::string& reason) const {
    return core::bad_input(path.string(), 0, reason);
  }
};

std::string lower(std::string text);
std::uint32_t u32_at(std::string_view bytes, std::size_t at);  // little-endian

core::Result<void> check_gltf(const Check& c, std::string_view bytes, bool glb);
core::Result<void> check_collada(const Check& c, std::string_view xml);

}  // namespace eugene::scenes::mesh_checks
