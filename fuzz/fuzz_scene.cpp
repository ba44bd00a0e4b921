// Scene YAML of any shape: the event guard, the schema and the ranges refuse
// it or load it, never a crash. Paths it names resolve beside a folder that
// does not exist, so no real file is read.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "scenes/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)eugene::scenes::parse_scene(std::string_view(reinterpret_cast<const char*>(data), size),
                                    "/nonexistent/eugene-fuzz/scene.yaml");
  return 0;
}
