#pragma once
// Triangle meshes of the scene's shapes, for the file exporters and the
// renderer: outward unit normals, counter-clockwise faces seen from outside.

#include <array>
#include <cstdint>
#include <vector>

#include "core/geometry.h"
#include "scenes/shapes.h"

namespace eugene::exporters {

struct ShapeMesh {
  std::vector<core::Vec3> positions;  // [m, the shape's local frame]
  std::vector<core::Vec3> normals;    // unit
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

// Round shapes get 32 segments around (spheres and capsule ends 16 rings);
// flat faces get their own vertices so edges stay sharp. A TriangleMesh is
// flat-shaded and loses its zero-area triangles (they have no normal), so
// the result may be empty.
ShapeMesh tessellate(const scenes::Shape& shape);

}  // namespace eugene::exporters
