#include "scenes/shapes.h"

#include <cmath>

namespace eugene::scenes {
namespace {

bool positive(double value) { return std::isfinite(value) && value > 0.0; }

std::optional<std::string> check(const Box& box) {
  for (int i = 0; i < 3; ++i)
    if (!positive(box.half_extents[i])) return "box half extents must be positive and finite";
  return std::nullopt;
}

std::optional<std::string> check(const Cylinder& cylinder) {
  if (!positive(cylinder.radius) || !positive(cylinder.height))
    return "cylinder radius and height must be positive and finite";
  return std::nullopt;
}

std::optional<std::string> check(const Sphere& sphere) {
  if (!positive(sphere.radius)) return "sphere radius must be positive and finite";
  return std::nullopt;
}

std::optional<std::string> check(const Capsule& capsule) {
  // A zero length is a sphere and still a valid capsule.
  if (!positive(capsule.radius) || !std::isfinite(capsule.length) || capsule.length < 0.0)
    return "capsule radius must be positive and its length non-negative, both finite";
  return std::nullopt;
}

std::optional<std::string> check(const TriangleMesh& mesh) {
  if (mesh.vertices.empty() || mesh.triangles.empty()) return "mesh has no triangles";
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    if (!mesh.vertices[i].allFinite()) return "mesh vertex " + std::to_string(i) + " is not finite";
  const std::size_t count = mesh.vertices.size();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (std::uint32_t index : mesh.triangles[t])
      if (index >= count)
        return "mesh triangle " + std::to_string(t) + " uses vertex " + std::to_string(index) + " of " +
               std::to_string(count);
  return std::nullopt;
}

}  // namespace

std::optional<std::string> validate(const Shape& shape) {
  return std::visit([](const auto& s) { return check(s); }, shape);
}

Bounds bounds(const TriangleMesh& mesh) {
  Bounds result;
  if (mesh.vertices.empty()) return result;
  result.min = result.max = mesh.vertices.front();
  for (const core::Vec3& v : mesh.vertices) {
    result.min = result.min.cwiseMin(v);
    result.max = result.max.cwiseMax(v);
  }
  return result;
}

}  // namespace eugene::scenes
