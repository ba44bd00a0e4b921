#pragma once
// Writing the project's motion library and mannequin as files.

#include <filesystem>
#include <vector>

#include "core/error.h"

namespace eugene::gaitgen {

// Writes <assets>/motion/<clip>.bvh for every clip of default_library() and
// <assets>/mannequin/mannequin.bvh (the rest pose, one frame), in the BVH
// writer's defaults (centimetres, Y up). Returns the files written, in order.
core::Result<std::vector<std::filesystem::path>> write_library(const std::filesystem::path& assets);

}  // namespace eugene::gaitgen
