#pragma once
// The geometry vocabulary of scenes and the collision world. Every length is in
// metres; a shape is described in its own local frame and placed by a pose.
// These are plain values: FCL and assimp types stay inside scenes/*.cpp.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/geometry.h"

namespace eugene::scenes {

// Centred on the local origin, edges along the local axes.
struct Box {
  core::Vec3 half_extents = core::Vec3::Zero();  // [m] half side lengths along local X, Y, Z
};

// Axis along local Z, centred on the local origin (z from -height/2 to +height/2).
struct Cylinder {
  double radius = 0.0;  // [m]
  double height = 0.0;  // [m] full height along local Z
};

struct Sphere {
  double radius = 0.0;  // [m]
};

// A cylinder with hemispherical caps, axis along local Z, centred on the local
// origin. `length` is the distance between the cap centres (FCL's convention),
// so the full extent along Z is length + 2 * radius.
struct Capsule {
  double radius = 0.0;  // [m]
  double length = 0.0;  // [m] between the cap centres
};

// A triangle soup. For collision it is a surface, not a solid: a shape entirely
// inside a closed mesh touches no triangle and does not collide with it.
struct TriangleMesh {
  std::vector<core::Vec3> vertices;                     // [m, local]
  std::vector<std::array<std::uint32_t, 3>> triangles;  // indices into `vertices`
};

using Shape = std::variant<Box, Cylinder, Sphere, Capsule, TriangleMesh>;

// A named rigid shape placed in the world.
struct Body {
  std::string name;  // unique within a world; queries report bodies by it
  Shape shape;
  core::Transform pose = core::Transform::Identity();  // local → world [m, world]
};

// Why the shape is unusable (non-positive or non-finite sizes, an empty mesh,
// an index out of range, a non-finite vertex), or nullopt when it is fine.
std::optional<std::string> validate(const Shape& shape);

// Axis-aligned bounds of a mesh's vertices [m, local]; both zero for an empty mesh.
struct Bounds {
  core::Vec3 min = core::Vec3::Zero();
  core::Vec3 max = core::Vec3::Zero();
  core::Vec3 extents() const { return max - min; }
};
Bounds bounds(const TriangleMesh& mesh);

}  // namespace eugene::scenes
