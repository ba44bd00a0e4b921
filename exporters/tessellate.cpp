#include "exporters/tessellate.h"

#include <cmath>
#include <variant>

namespace eugene::exporters {
namespace {

using core::Vec3;

constexpr int kAround = 32;
constexpr int kRings = 16;  // from pole to pole of a sphere

class MeshBuilder {
 public:
  std::uint32_t vertex(const Vec3& position, const Vec3& normal) {
    mesh_.positions.push_back(position);
    mesh_.normals.push_back(normal.normalized());
    return static_cast<std::uint32_t>(mesh_.positions.size() - 1);
  }
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) { mesh_.triangles.push_back({a, b, c}); }
  void quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    triangle(a, b, c);
    triangle(a, c, d);
  }
  ShapeMesh take() { return std::move(mesh_); }

 private:
  ShapeMesh mesh_;
};

Vec3 around(int k) {
  const double phi = 2.0 * core::kPi * k / kAround;
  return {std::cos(phi), std::sin(phi), 0.0};
}

ShapeMesh box(const scenes::Box& b) {
  MeshBuilder m;
  const Vec3 h = b.half_extents;
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {-1.0, 1.0}) {
      const int ua = (axis + 1) % 3, va = (axis + 2) % 3;  // unit(ua) x unit(va) = unit(axis)
      const Vec3 n = side * Vec3::Unit(axis);
      const auto corner = [&](double du, double dv) {
        return m.vertex(
            side * h[axis] * Vec3::Unit(axis) + du * h[ua] * Vec3::Unit(ua) + dv * h[va] * Vec3::Unit(va), n);
      };
      const auto p0 = corner(-1, -1), p1 = corner(1, -1), p2 = corner(1, 1), p3 = corner(-1, 1);
      if (side > 0) {
        m.quad(p0, p1, p2, p3);
      } else {
        m.quad(p0, p3, p2, p1);
      }
    }
  return m.take();
}

// A surface of revolution about Z through rings (z, radius) from bottom to
// top, radius 0 rings being poles; normals from `normal_of(ring, direction)`.
template <class Normal>
void revolve(MeshBuilder& m, const std::vector<std::pair<double, double>>& rings, Normal normal_of) {
  std::vector<std::vector<std::uint32_t>> ids;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const auto [z, radius] = rings[r];
    std::vector<std::uint32_t> ring;
    if (radius == 0.0) {
      ring.push_back(m.vertex({0, 0, z}, normal_of(r, Vec3::Zero())));
    } else {
      for (int k = 0; k < kAround; ++k)
        ring.push_back(m.vertex(radius * around(k) + Vec3(0, 0, z), normal_of(r, around(k))));
    }
    ids.push_back(std::move(ring));
  }
  for (std::size_t r = 0; r + 1 < ids.size(); ++r) {
    const auto& lo = ids[r];
    const auto& hi = ids[r + 1];
    for (int k = 0; k < kAround; ++k) {
      const int k1 = (k + 1) % kAround;
      if (lo.size() == 1) {
        m.triangle(lo[0], hi[k1], hi[k]);
      } else if (hi.size() == 1) {
        m.triangle(lo[k], lo[k1], hi[0]);
      } else {
        m.quad(lo[k], lo[k1], hi[k1], hi[k]);
      }
    }
  }
}

ShapeMesh cylinder(const scenes::Cylinder& c) {
  MeshBuilder m;
  const double z = 0.5 * c.height;
  revolve(m, {{-z, c.radius}, {z, c.radius}}, [](std::size_t, const Vec3& out) { return out; });
  // Caps with their own vertices: flat normals.
  for (double side : {-1.0, 1.0}) {
    const Vec3 n(0, 0, side);
    const auto centre = m.vertex(side * z * Vec3::UnitZ(), n);
    std::vector<std::uint32_t> ring;
    for (int k = 0; k < kAround; ++k)
      ring.push_back(m.vertex(c.radius * around(k) + side * z * Vec3::UnitZ(), n));
    for (int k = 0; k < kAround; ++k) {
      const int k1 = (k + 1) % kAround;
      if (side > 0) {
        m.triangle(centre, ring[k], ring[k1]);
      } else {
        m.triangle(centre, ring[k1], ring[k]);
      }
    }
  }
  return m.take();
}

// A sphere of `radius` split at its equator and the halves moved apart by
// `length` (0 for a sphere, the cap centres' distance for a capsule).
ShapeMesh rounded(double radius, double length) {
  MeshBuilder m;
  std::vector<std::pair<double, double>> rings;  // (z, radius)
  std::vector<double> centres;                   // z of each ring's sphere centre
  for (int r = 0; r <= kRings; ++r) {
    const double theta = core::kPi * r / kRings;  // from the bottom pole
    const bool pole = r == 0 || r == kRings;
    const auto add = [&](double centre) {
      rings.emplace_back(centre - radius * std::cos(theta), pole ? 0.0 : radius * std::sin(theta));
      centres.push_back(centre);
    };
    if (2 * r <= kRings) add(-0.5 * length);
    if (2 * r >= kRings && !(2 * r == kRings && length == 0.0)) add(0.5 * length);
  }
  revolve(m, rings, [&](std::size_t r, const Vec3& out) {
    return Vec3(rings[r].second * out + Vec3(0, 0, rings[r].first - centres[r]));
  });
  return m.take();
}

ShapeMesh triangles(const scenes::TriangleMesh& t) {
  MeshBuilder m;
  for (const auto& tri : t.triangles) {
    const Vec3 &a = t.vertices[tri[0]], &b = t.vertices[tri[1]], &c = t.vertices[tri[2]];
    const Vec3 n = (b - a).cross(c - a);
    if (!(n.norm() > 1e-12)) continue;
    const auto ia = m.vertex(a, n), ib = m.vertex(b, n), ic = m.vertex(c, n);
    m.triangle(ia, ib, ic);
  }
  return m.take();
}

}  // namespace

ShapeMesh tessellate(const scenes::Shape& shape) {
  return std::visit(
      [](const auto& s) -> ShapeMesh {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, scenes::Box>) return box(s);
        if constexpr (std::is_same_v<S, scenes::Cylinder>) return cylinder(s);
        if constexpr (std::is_same_v<S, scenes::Sphere>) return rounded(s.radius, 0.0);
        if constexpr (std::is_same_v<S, scenes::Capsule>) return rounded(s.radius, s.length);
        if constexpr (std::is_same_v<S, scenes::TriangleMesh>) return triangles(s);
      },
      shape);
}

}  // namespace eugene::exporters
