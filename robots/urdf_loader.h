#pragma once
// Robots from URDF files, read by urdfdom (DESIGN §6) after every element is
// checked at its line (urdf_document.h).

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "robots/robot_model.h"

namespace eugene::robots {

struct UrdfLoadOptions {
  // Folders the robot's meshes may come from, besides the URDF's own folder:
  // package://NAME/REST is DIR/NAME/REST, or, where no search-path folder
  // has that file, REST under the nearest ancestor of the URDF's folder
  // inside DIR.
  std::vector<std::filesystem::path> search_path;
  std::size_t max_file_bytes = std::size_t{64} << 20;
};

// The robot of a URDF file, mesh paths resolved (not yet read). kMissingInput
// when the file cannot be read; kBadInput "file:line: reason" for malformed
// XML, a missing parent or child link, two parents, a cycle, an unknown or
// unsupported joint type (floating and planar), a revolute or prismatic joint
// without limits, lower > upper, a non-finite number, a zero axis, a bad
// mimic, a bad geometry or a mesh outside the allowed folders.
core::Result<RobotModel> load_urdf(const std::filesystem::path& file, const UrdfLoadOptions& options = {});

// The same from the file's text; `file` names it in errors and is where
// relative mesh paths start.
core::Result<RobotModel> parse_urdf(const std::string& text, const std::filesystem::path& file,
                                    const UrdfLoadOptions& options = {});

}  // namespace eugene::robots
