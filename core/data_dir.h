#pragma once
// Where Eugene's own data is found at run time — the built-in scenes, motion
// library and mannequin (assets/) and the Blender scripts (blender/): in
// share/eugene beside the executable or above it (the build tree, which links
// them there; an install prefix's bin/ and share/). No build path is baked
// into a binary, so a build tree or an installed copy can move.

#include <filesystem>

namespace eugene::core {

// $EUGENE_DATA_DIR when set, else the first share/eugene found from the
// running executable's folder upward; empty when there is none.
std::filesystem::path data_dir();

}  // namespace eugene::core
