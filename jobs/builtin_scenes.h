#pragma once
// The built-in scenes (assets/scenes/: mariachi, pizza, columns, factory),
// named on the command line by their bare name.

#include <filesystem>
#include <string>

namespace eugene::jobs {

// The scene file `name` means: a bare name (no extension, no '/') that is
// not a regular file here is a built-in scene, even when a folder of that
// name is; anything else is the file it names.
std::filesystem::path scene_file(const std::string& name);

}  // namespace eugene::jobs
