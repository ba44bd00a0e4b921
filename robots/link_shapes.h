#pragma once
// A robot's visual or collision geometry as scene shapes placed in each
// link's frame: boxes, cylinders and spheres as they are, meshes read through
// the scenes' restricted import (scenes/mesh_import.h: STL, COLLADA, OBJ,
// PLY, glTF, in a child process) and scaled as the URDF says.

#include <array>
#include <optional>
#include <vector>

#include "core/error.h"
#include "robots/robot_model.h"
#include "scenes/shapes.h"

namespace eugene::robots {

struct LinkShape {
  int link = -1;      // RobotModel::links index
  scenes::Body body;  // named "<link>:visual<i>" or "<link>:collision<i>"; pose in the link frame [m]
  std::optional<std::array<double, 4>> rgba;  // the URDF's colour, visuals only
};

enum class GeometrySet { kVisual, kCollision };

// Every shape of the set, links in model order; a mesh file used several
// times is read once. The mesh import's errors (kMissingInput, kBadInput)
// name the URDF file and the line of the <visual> or <collision> element.
core::Result<std::vector<LinkShape>> link_shapes(const RobotModel& model, GeometrySet set);

}  // namespace eugene::robots
