#include "locomotion/velocity_space.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

namespace eugene::locomotion {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
// Each vertex carries the index of its point in Impl::points.
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, Tds>;
using CgalPoint = Kernel::Point_2;

double cross(const core::Vec2& a, const core::Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// A number for a message, four significant digits.
std::string num(double x) {
  std::ostringstream out;
  out.precision(4);
  out << x;
  return out.str();
}

core::Result<void> check_settings(const VelocitySpaceSettings& s) {
  const bool ok = std::isfinite(s.omega_scale) && s.omega_scale > 0.0 && std::isfinite(s.merge_tolerance) &&
                  s.merge_tolerance >= 0.0 && std::isfinite(s.min_hull_width) && s.min_hull_width >= 0.0 &&
                  std::isfinite(s.min_play_rate) && std::isfinite(s.max_play_rate) && s.min_play_rate > 0.0 &&
                  s.min_play_rate <= 1.0 && s.max_play_rate >= 1.0;
  if (!ok)
    return core::fail(core::ErrorCode::kBadInput,
                      "velocity space: settings need omega_scale > 0, tolerances >= 0 and "
                      "0 < min_play_rate <= 1 <= max_play_rate");
  return {};
}

// Narrowest extent of a convex polygon over all directions: the minimum over
// edges of the farthest vertex from that edge's line (rotating calipers).
double polygon_width(const std::vector<core::Vec2>& poly) {
  double width = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const core::Vec2 e = poly[(i + 1) % poly.size()] - poly[i];
    const double length = e.norm();
    if (length == 0.0) continue;
    double farthest = 0.0;
    for (const core::Vec2& p : poly) farthest = std::max(farthest, std::abs(cross(e, p - poly[i])) / length);
    width = std::min(width, farthest);
  }
  return width;
}

}  // namespace

struct VelocitySpace::Impl {
  VelocitySpaceSettings settings;
  std::vector<VelocityPoint> points;  // kept, ids ascending; vertex info indexes this
  std::vector<MergedPoint> merged;
  std::vector<std::array<int, 2>> edges;
  std::vector<std::array<int, 3>> triangles;
  Delaunay dt;  // in the scaled plane (v, omega_scale · ω)
  VelocityHull hull;
  // Per hull edge i (hull vertex i → i + 1): point indices of its two ends and
  // of the third vertex of the triangle on its inner side.
  std::vector<std::array<int, 3>> hull_edges;

  core::Vec2 scaled(const core::Vec2& p) const { return core::Vec2(p.x(), settings.omega_scale * p.y()); }
  core::Vec2 at(int index) const { return core::Vec2(points[index].v, points[index].omega); }
  VelocityQuery locate(const core::Vec2& q) const;
};

namespace {

// Weights on a segment a → b for the point at parameter t, with a third
// vertex `c` at weight 0, tagged as vertex or edge.
void set_segment_weights(VelocityQuery& out, int a, int b, int c, double t) {
  if (t <= 0.0) {
    out.ids = {a, b, c};
    out.weights = {1.0, 0.0, 0.0};
    out.location = Location::kVertex;
  } else if (t >= 1.0) {
    out.ids = {b, a, c};
    out.weights = {1.0, 0.0, 0.0};
    out.location = Location::kVertex;
  } else {
    out.ids = {a, b, c};
    out.weights = {1.0 - t, t, 0.0};
    out.location = Location::kEdge;
  }
}

}  // namespace

VelocityQuery VelocitySpace::Impl::locate(const core::Vec2& q) const {
  VelocityQuery out;
  out.blended = q;
  const core::Vec2 qs = scaled(q);
  Delaunay::Locate_type type;
  int li = 0;
  Delaunay::Face_handle face = dt.locate(CgalPoint(qs.x(), qs.y()), type, li);

  if (type == Delaunay::VERTEX) {
    const Delaunay::Vertex_handle vertex = face->vertex(li);
    // The walk may stop in an infinite face; any finite face around the vertex
    // gives the same weights, take the first one of the circulation.
    Delaunay::Face_circulator around = dt.incident_faces(vertex);
    while (dt.is_infinite(around)) ++around;
    const int i = around->index(vertex);
    set_segment_weights(out, vertex->info(), around->vertex(Delaunay::ccw(i))->info(),
                        around->vertex(Delaunay::cw(i))->info(), 0.0);
  } else if (type == Delaunay::EDGE) {
    if (dt.is_infinite(face)) {
      const Delaunay::Face_handle inner = face->neighbor(li);
      li = inner->index(face);
      face = inner;
    }
    const int a = face->vertex(Delaunay::ccw(li))->info();
    const int b = face->vertex(Delaunay::cw(li))->info();
    const core::Vec2 as = scaled(at(a));
    const core::Vec2 e = scaled(at(b)) - as;
    set_segment_weights(out, a, b, face->vertex(li)->info(),
                        std::clamp((qs - as).dot(e) / e.squaredNorm(), 0.0, 1.0));
  } else if (type == Delaunay::FACE) {
    std::array<core::Vec2, 3> p;
    for (int k = 0; k < 3; ++k) {
      out.ids[k] = face->vertex(k)->info();
      p[k] = scaled(at(out.ids[k]));
    }
    // Sub-triangle areas; exact predicates put q inside, so a negative value
    // is a rounding error of order 1e-16 and is cut to zero.
    double sum = 0.0;
    for (int k = 0; k < 3; ++k) {
      out.weights[k] = std::max(0.0, cross(p[(k + 1) % 3] - qs, p[(k + 2) % 3] - qs));
      sum += out.weights[k];
    }
    for (double& w : out.weights) w /= sum;
    out.location = Location::kFace;
  } else {
    const HullPoint projected = hull.closest_boundary_point(q.x(), q.y());
    const std::array<int, 3>& edge = hull_edges[projected.edge];
    set_segment_weights(out, edge[0], edge[1], edge[2], projected.t);
    out.inside = false;
    out.blended = projected.point;
    out.distance = projected.distance;
    const double v_blended = projected.point.x();
    const double ratio = v_blended > 0.0 ? q.x() / v_blended : std::numeric_limits<double>::quiet_NaN();
    const bool in_bounds = ratio >= settings.min_play_rate && ratio <= settings.max_play_rate;
    out.play_rate = in_bounds ? ratio
                              : std::clamp(std::isnan(ratio) ? 1.0 : ratio, settings.min_play_rate,
                                           settings.max_play_rate);
    out.speed_residual = q.x() - out.play_rate * v_blended;
    out.play_rate_clamped = !in_bounds && out.speed_residual != 0.0;
  }

  // Canonical order: ids ascending, so results do not depend on CGAL's
  // vertex order within a face.
  std::array<std::pair<int, double>, 3> pairs;
  for (int k = 0; k < 3; ++k) pairs[k] = {points[out.ids[k]].id, out.weights[k]};
  std::sort(pairs.begin(), pairs.end());
  for (int k = 0; k < 3; ++k) std::tie(out.ids[k], out.weights[k]) = pairs[k];
  return out;
}

VelocitySpace::VelocitySpace(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

core::Result<VelocitySpace> VelocitySpace::build(std::vector<VelocityPoint> points,
                                                 const VelocitySpaceSettings& settings) {
  if (auto ok = check_settings(settings); !ok) return std::unexpected(ok.error());
  for (const VelocityPoint& p : points)
    if (!std::isfinite(p.v) || !std::isfinite(p.omega))
      return core::fail(core::ErrorCode::kBadInput,
                        "velocity space: cycle " + std::to_string(p.id) + " has a non-finite velocity");
  std::sort(points.begin(), points.end(),
            [](const VelocityPoint& a, const VelocityPoint& b) { return a.id < b.id; });
  for (std::size_t i = 1; i < points.size(); ++i)
    if (points[i].id == points[i - 1].id)
      return core::fail(core::ErrorCode::kBadInput,
                        "velocity space: cycle id " + std::to_string(points[i].id) + " appears twice");

  auto impl = std::make_shared<Impl>();
  impl->settings = settings;
  // Greedy merge in id order: each point joins the first kept point within
  // the tolerance, so the lowest id of a cluster is the one kept.
  for (VelocityPoint& p : points) {
    const core::Vec2 ps = impl->scaled(core::Vec2(p.v, p.omega));
    const auto near = std::find_if(impl->points.begin(), impl->points.end(), [&](const VelocityPoint& k) {
      return (impl->scaled(core::Vec2(k.v, k.omega)) - ps).norm() <= settings.merge_tolerance;
    });
    if (near != impl->points.end()) {
      impl->merged.push_back({near->id, p.id});
    } else {
      impl->points.push_back(std::move(p));
    }
  }
  std::sort(impl->merged.begin(), impl->merged.end(),
            [](const MergedPoint& a, const MergedPoint& b) { return a.merged_id < b.merged_id; });
  if (impl->points.size() < 3)
    return core::fail(core::ErrorCode::kBadInput,
                      "velocity space: fewer than three usable cycles (" + std::to_string(points.size()) +
                          " given, " + std::to_string(impl->points.size()) +
                          " after merging duplicates within " + num(settings.merge_tolerance) + " m/s)");

  try {
    Delaunay& dt = impl->dt;
    for (std::size_t i = 0; i < impl->points.size(); ++i) {
      const core::Vec2 ps = impl->scaled(impl->at(static_cast<int>(i)));
      dt.insert(CgalPoint(ps.x(), ps.y()))->info() = static_cast<int>(i);
    }
    const std::string collinear = "velocity space: the cycles are (nearly) collinear in (v, omega)";
    if (dt.dimension() < 2) return core::fail(core::ErrorCode::kBadInput, collinear + ": hull width 0");

    // Hull edges from the infinite faces (inf, a, b): a → b has the outside on
    // its left, so the counter-clockwise boundary edge is b → a.
    std::map<int, std::array<int, 2>> next;  // start → (end, inner third vertex)
    for (auto f = dt.all_faces_begin(); f != dt.all_faces_end(); ++f) {
      if (!dt.is_infinite(f)) continue;
      const int i = f->index(dt.infinite_vertex());
      next[f->vertex(Delaunay::cw(i))->info()] = {f->vertex(Delaunay::ccw(i))->info(),
                                                  dt.mirror_vertex(f, i)->info()};
    }
    // Start at the lowest (v, ω) boundary point, a deterministic choice.
    int start = next.begin()->first;
    for (const auto& [index, unused] : next) {
      const VelocityPoint &a = impl->points[index], &b = impl->points[start];
      if (std::pair(a.v, a.omega) < std::pair(b.v, b.omega)) start = index;
    }
    std::vector<core::Vec2> hull_scaled, hull_points;
    int current = start;
    do {
      const auto [end, third] = next.at(current);
      impl->hull_edges.push_back({current, end, third});
      hull_points.push_back(impl->at(current));
      hull_scaled.push_back(impl->scaled(impl->at(current)));
      current = end;
    } while (current != start && impl->hull_edges.size() <= next.size());
    if (current != start) return core::fail(core::ErrorCode::kInternal, "velocity space: open hull boundary");
    const double width = polygon_width(hull_scaled);
    if (width < settings.min_hull_width)
      return core::fail(core::ErrorCode::kBadInput, collinear + ": hull width " + num(width) +
                                                        " m/s < min_hull_width " +
                                                        num(settings.min_hull_width) + " m/s (omega_scale " +
                                                        num(settings.omega_scale) + " m/s per rad/s)");
    impl->hull = VelocityHull(std::move(hull_points), settings.omega_scale);

    std::set<std::array<int, 2>> edges;
    for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
      std::array<int, 3> ids;
      for (int k = 0; k < 3; ++k) ids[k] = impl->points[f->vertex(k)->info()].id;
      std::sort(ids.begin(), ids.end());
      impl->triangles.push_back(ids);
      edges.insert({ids[0], ids[1]});
      edges.insert({ids[0], ids[2]});
      edges.insert({ids[1], ids[2]});
    }
    std::sort(impl->triangles.begin(), impl->triangles.end());
    impl->edges.assign(edges.begin(), edges.end());
  } catch (const std::exception& e) {
    return core::fail(core::ErrorCode::kInternal, std::string("velocity space: CGAL failed: ") + e.what());
  }
  return VelocitySpace(std::move(impl));
}

core::Result<VelocityQuery> VelocitySpace::query(double v, double omega) const {
  if (!std::isfinite(v) || !std::isfinite(omega))
    return core::fail(core::ErrorCode::kBadInput, "velocity space: query velocity is not finite");
  try {
    return impl_->locate(core::Vec2(v, omega));
  } catch (const std::exception& e) {
    return core::fail(core::ErrorCode::kInternal, std::string("velocity space: CGAL failed: ") + e.what());
  }
}

const std::vector<VelocityPoint>& VelocitySpace::points() const { return impl_->points; }
const std::vector<MergedPoint>& VelocitySpace::merged() const { return impl_->merged; }
const std::vector<std::array<int, 2>>& VelocitySpace::edges() const { return impl_->edges; }
const std::vector<std::array<int, 3>>& VelocitySpace::triangles() const { return impl_->triangles; }
const VelocityHull& VelocitySpace::hull() const { return impl_->hull; }
const VelocitySpaceSettings& VelocitySpace::settings() const { return impl_->settings; }

}  // namespace eugene::locomotion
