#pragma once
// Where a file reference of a scene or robot file (a mesh) leads, kept inside
// the folders the user allowed, symbolic links resolved: a scene or a URDF,
// perhaps someone else's, names meshes, not arbitrary files.

#include <expected>
#include <filesystem>
#include <string>
#include <vector>

namespace eugene::scenes {

struct ResourceRoots {
  std::filesystem::path base_dir;                  // the referring file's folder
  std::string owner = "scene";                     // what refers, for the reasons: "the scene's folder"
  std::vector<std::filesystem::path> search_path;  // folders given by the user or the scene
  // URDF habit: package://NAME/REST where no search-path folder has
  // NAME/REST resolves as A/REST for the nearest ancestor A of base_dir that lies in a
  // search-path folder (a robot description copied without its package name,
  // e.g. example-robot-data's).
  bool package_from_ancestors = false;
};

// The existing regular file `uri` names: package://NAME/REST and
// model://NAME/REST as DIR/NAME/REST for the first search-path folder DIR that
// has it; a plain path relative to base_dir. The reason, one line, when it is
// refused: leaves the allowed folders (by name or through a link), not found,
// not a regular file, or an unsupported scheme. `what` names the file in it
// ("mesh file").
std::expected<std::filesystem::path, std::string> resolve_resource(const std::string& uri,
                                                                   const ResourceRoots& roots,
                                                                   const std::string& what);

// Whether `path` lies in `dir` or below it once both are resolved (symbolic
// links followed as far as they exist).
bool lies_in(const std::filesystem::path& path, const std::filesystem::path& dir);
// The same by the names alone, links not followed.
bool lies_in_lexically(const std::filesystem::path& path, const std::filesystem::path& dir);

}  // namespace eugene::scenes
