// The structural check of mesh files, before assimp: any bytes, under any of
// the formats (the first byte picks it), are refused or passed, never a crash.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "scenes/mesh_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* const kNames[] = {"/nonexistent/m.glb", "/nonexistent/m.gltf", "/nonexistent/m.dae",
                                       "/nonexistent/m.ply", "/nonexistent/m.stl",  "/nonexistent/m.obj"};
  const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  (void)eugene::scenes::check_mesh_file(kNames[data[0] % 6], bytes);
  (void)eugene::scenes::reference_inside(bytes);
  return 0;
}
