#pragma once
// Scene files (YAML, docs/scene-format.md). Every schema mistake is one
// kBadInput error "file:line: key: reason". The file is size-capped before it
// is read, and an event pass counts nodes and nesting depth and refuses
// aliases before any tree is built. Meshes resolve relative to the scene
// file; package:// and model:// URIs resolve through the search path.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "scenes/scene.h"

namespace eugene::scenes {

struct SceneLimits {
  std::size_t max_file_bytes = 4u << 20;  // 4 MiB of YAML
  std::size_t max_nodes = 200'000;
  int max_depth = 32;
};

struct SceneLoadOptions {
  // Folders searched for package://NAME/... and model://NAME/... (NAME is a
  // folder directly inside one of them); the scene's own search_path entries
  // come first.
  std::vector<std::filesystem::path> search_path;
  SceneLimits limits;
};

core::Result<Scene> parse_scene(std::string_view yaml, const std::filesystem::path& file,
                                const SceneLoadOptions& options = {});
core::Result<Scene> load_scene(const std::filesystem::path& file, const SceneLoadOptions& options = {});

}  // namespace eugene::scenes
