#pragma once
// Furniture as triangle meshes for the benchmarks (tables, shelves, chairs,
// columns or plants), tessellated by a detail factor so that scenes of a
// chosen triangle count can be built.

#include <cmath>
#include <cstdint>

#include "core/geometry.h"
#include "core/rng.h"
#include "scenes/shapes.h"

namespace eugene::bench {

using core::Transform;
using core::Vec3;
using scenes::TriangleMesh;

// A box as an n×n grid on each face.
inline void add_box(TriangleMesh& mesh, const Transform& pose, const Vec3& half, int n) {
  for (int axis = 0; axis < 3; ++axis) {
    for (double side : {-1.0, 1.0}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
      for (int i = 0; i <= n; ++i) {
        for (int j = 0; j <= n; ++j) {
          Vec3 p;
          p[axis] = side * half[axis];
          p[u] = half[u] * (2.0 * i / n - 1.0);
          p[v] = half[v] * (2.0 * j / n - 1.0);
          mesh.vertices.push_back(pose * p);
        }
      }
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          const std::uint32_t a = first + i * (n + 1) + j, b = a + n + 1;
          mesh.triangles.push_back({a, b, a + 1});
          mesh.triangles.push_back({a + 1, b, b + 1});
        }
      }
    }
  }
}

// A capped cylinder along local Z with s segments and r rings.
inline void add_cylinder(TriangleMesh& mesh, const Transform& pose, double radius, double height, int s,
                         int r) {
  const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
  for (int ring = 0; ring <= r; ++ring)
    for (int k = 0; k < s; ++k) {
      const double a = 2.0 * core::kPi * k / s;
      mesh.vertices.push_back(
          pose * Vec3(radius * std::cos(a), radius * std::sin(a), height * (double(ring) / r - 0.5)));
    }
  for (int ring = 0; ring < r; ++ring)
    for (int k = 0; k < s; ++k) {
      const std::uint32_t a = first + ring * s + k, b = first + ring * s + (k + 1) % s;
      mesh.triangles.push_back({a, b, a + s});
      mesh.triangles.push_back({b, b + s, a + s});
    }
  for (int cap = 0; cap < 2; ++cap) {
    const auto centre = static_cast<std::uint32_t>(mesh.vertices.size());
    mesh.vertices.push_back(pose * Vec3(0, 0, height * (cap - 0.5)));
    const std::uint32_t ring = first + cap * r * s;
    for (int k = 0; k < s; ++k) mesh.triangles.push_back({centre, ring + k, ring + (k + 1) % s});
  }
}

inline Transform at(const Transform& base, double x, double y, double z) {
  Transform t = Transform::Identity();
  t.translation() = Vec3(x, y, z);
  return base * t;
}

// One piece of furniture of four kinds, `detail` scaling its tessellation.
inline TriangleMesh furniture(int kind, const Transform& pose, double detail, core::Rng& rng) {
  TriangleMesh mesh;
  const int s = static_cast<int>(std::lround(8 * detail));
  const int r = std::max(1, static_cast<int>(std::lround(detail)));
  const int n = std::max(1, static_cast<int>(std::lround(2 * detail)));
  switch (kind) {
    case 0: {  // table
      const double w = rng.uniform(0.4, 0.8), d = rng.uniform(0.3, 0.5);
      add_box(mesh, at(pose, 0, 0, 0.73), Vec3(w, d, 0.02), n);
      for (double sx : {-1.0, 1.0})
        for (double sy : {-1.0, 1.0})
          add_cylinder(mesh, at(pose, sx * (w - 0.05), sy * (d - 0.05), 0.36), 0.025, 0.72, s, r);
      break;
    }
    case 1: {  // shelf: sides, back and boards
      const double w = rng.uniform(0.4, 0.9), h = rng.uniform(1.2, 2.0);
      for (double sx : {-1.0, 1.0}) add_box(mesh, at(pose, sx * w, 0, h / 2), Vec3(0.015, 0.2, h / 2), n);
      add_box(mesh, at(pose, 0, 0.19, h / 2), Vec3(w, 0.01, h / 2), n);
      for (int b = 0; b < 5; ++b)
        add_box(mesh, at(pose, 0, 0, 0.05 + b * (h - 0.1) / 4), Vec3(w, 0.2, 0.015), n);
      break;
    }
    case 2: {  // chair
      add_box(mesh, at(pose, 0, 0, 0.45), Vec3(0.22, 0.22, 0.02), n);
      add_box(mesh, at(pose, 0, 0.21, 0.7), Vec3(0.22, 0.015, 0.25), n);
      for (double sx : {-1.0, 1.0})
        for (double sy : {-1.0, 1.0})
          add_cylinder(mesh, at(pose, sx * 0.19, sy * 0.19, 0.22), 0.018, 0.44, s, r);
      break;
    }
    default: {  // round column or pot plant
      add_cylinder(mesh, at(pose, 0, 0, 0.5), rng.uniform(0.15, 0.35), 1.0, 2 * s, 2 * r);
      break;
    }
  }
  return mesh;
}

}  // namespace eugene::bench
