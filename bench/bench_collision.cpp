// The planner's inner loop: the reduced model of a walking actor (a vertical
// cylinder, r 0.3 m, h 1.8 m) checked against furnished rooms of ~25k and
// ~160k triangles, each piece of furniture its own body (broadphase culling),
// and for comparison the same room as one mesh (FCL's BVH alone). Poses are
// drawn in free space (≥ 0.3 m from anything), near obstacles (free, < 0.3 m)
// and in collision.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

#include "core/rng.h"
#include "scenes/collision_world.h"

namespace {

using eugene::core::Transform;
using eugene::core::Vec3;
using namespace eugene::scenes;

const Cylinder kActor{0.3, 1.8};
constexpr double kRoom = 10.0;  // [m] half size of the square room

// A box as an n×n grid on each face.
void add_box(TriangleMesh& mesh, const Transform& pose, const Vec3& half, int n) {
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
void add_cylinder(TriangleMesh& mesh, const Transform& pose, double radius, double height, int s, int r) {
  const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
  for (int ring = 0; ring <= r; ++ring)
    for (int k = 0; k < s; ++k) {
      const double a = 2.0 * M_PI * k / s;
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

Transform at(const Transform& base, double x, double y, double z) {
  Transform t = Transform::Identity();
  t.translation() = Vec3(x, y, z);
  return base * t;
}

// One piece of furniture of four kinds, `detail` scaling its tessellation.
TriangleMesh furniture(int kind, const Transform& pose, double detail, eugene::core::Rng& rng) {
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

std::vector<Body> room(double detail) {
  std::vector<Body> bodies;
  eugene::core::Rng rng = eugene::core::Rng::stream(1, "bench-room");
  for (int wall = 0; wall < 4; ++wall) {
    TriangleMesh mesh;
    Transform pose(Eigen::AngleAxisd(wall * M_PI / 2, Vec3::UnitZ()));
    add_box(mesh, at(pose, kRoom, 0, 1.25), Vec3(0.1, kRoom, 1.25),
            static_cast<int>(std::lround(4 * detail)));
    bodies.push_back({"wall" + std::to_string(wall), std::move(mesh)});
  }
  // A 7×7 grid of pieces with jitter and random yaw, leaving aisles between.
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j) {
      Transform pose(Eigen::AngleAxisd(rng.uniform(0, 2 * M_PI), Vec3::UnitZ()));
      pose.translation() =
          Vec3(-7.5 + 2.5 * i + rng.uniform(-0.4, 0.4), -7.5 + 2.5 * j + rng.uniform(-0.4, 0.4), 0);
      const int kind = static_cast<int>(rng.below(4));
      bodies.push_back({"piece" + std::to_string(i * 7 + j), furniture(kind, pose, detail, rng)});
    }
  return bodies;
}

std::size_t triangles(const std::vector<Body>& bodies) {
  std::size_t count = 0;
  for (const Body& b : bodies) count += std::get<TriangleMesh>(b.shape).triangles.size();
  return count;
}

std::vector<Body> merged(const std::vector<Body>& bodies) {
  TriangleMesh all;
  for (const Body& b : bodies) {
    const auto& mesh = std::get<TriangleMesh>(b.shape);
    const auto offset = static_cast<std::uint32_t>(all.vertices.size());
    all.vertices.insert(all.vertices.end(), mesh.vertices.begin(), mesh.vertices.end());
    for (auto t : mesh.triangles) all.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  return {Body{"room", std::move(all)}};
}

enum Kind { kFree, kNear, kColliding, kAnywhere };

struct Fixture {
  std::size_t triangles = 0;
  CollisionWorld world;
  std::array<std::vector<Transform>, 4> poses;  // by Kind
};

// The tessellation whose room is nearest `target` triangles.
double detail_for(std::size_t target) {
  double best = 1.0;
  std::size_t best_error = SIZE_MAX;
  for (double detail = 0.5; detail <= 6.0; detail += 0.125) {
    const std::size_t count = triangles(room(detail));
    const std::size_t error = count > target ? count - target : target - count;
    if (error < best_error) best_error = error, best = detail;
  }
  return best;
}

constexpr std::size_t kPosesPerKind = 2048;

Fixture& fixture(std::size_t target, bool one_mesh) {
  static std::map<std::pair<std::size_t, bool>, Fixture> cache;
  auto it = cache.find({target, one_mesh});
  if (it != cache.end()) return it->second;
  const double detail = detail_for(target);
  std::vector<Body> bodies = room(detail);
  const std::size_t count = triangles(bodies);
  if (one_mesh) bodies = merged(bodies);
  auto world = CollisionWorld::build(std::move(bodies));
  if (!world) std::abort();
  Fixture f{count, std::move(*world), {}};
  // Poses are classified with the per-piece world, so both layouts are timed
  // on identical poses; kAnywhere is the planner's uniform sampling.
  auto reference = CollisionWorld::build(room(detail));
  auto probe = Probe::make(kActor);
  eugene::core::Rng rng = eugene::core::Rng::stream(2, "bench-poses");
  auto full = [&](Kind kind) { return f.poses[kind].size() >= kPosesPerKind; };
  while (!full(kFree) || !full(kNear) || !full(kColliding) || !full(kAnywhere)) {
    Transform pose = Transform::Identity();
    pose.translation() = Vec3(rng.uniform(-kRoom, kRoom), rng.uniform(-kRoom, kRoom), 0.9 + 1e-3);
    if (!full(kAnywhere)) f.poses[kAnywhere].push_back(pose);
    const double d = reference->distance(*probe, pose).distance;
    const Kind kind = d <= 0.0 ? kColliding : (d < 0.3 ? kNear : kFree);
    if (!full(kind)) f.poses[kind].push_back(pose);
  }
  return cache.emplace(std::pair{target, one_mesh}, std::move(f)).first->second;
}

const char* kKindNames[] = {"free", "near", "colliding", "anywhere"};

template <class Query>
void run(benchmark::State& state, Query query) {
  const auto target = static_cast<std::size_t>(state.range(0)) * 1000;
  const bool one_mesh = state.range(1) != 0;
  const auto kind = static_cast<Kind>(state.range(2));
  Fixture& f = fixture(target, one_mesh);
  auto probe = Probe::make(kActor);
  const auto& poses = f.poses[kind];
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(query(f.world, *probe, poses[i]));
    i = (i + 1) % poses.size();
  }
  state.SetLabel(std::to_string(f.triangles / 1000) + "k tris, " + (one_mesh ? "one mesh" : "per piece") +
                 ", " + kKindNames[kind]);
}

void BM_Collides(benchmark::State& state) {
  run(state,
      [](const CollisionWorld& w, Probe& p, const Transform& t) { return w.collides(p, t).has_value(); });
}

void BM_ClearBy10cm(benchmark::State& state) {
  run(state, [](const CollisionWorld& w, Probe& p, const Transform& t) { return w.clear_by(p, t, 0.1); });
}

void BM_Distance(benchmark::State& state) {
  run(state, [](const CollisionWorld& w, Probe& p, const Transform& t) { return w.distance(p, t).distance; });
}

void arguments(benchmark::internal::Benchmark* b) {
  for (int thousand_triangles : {25, 160})
    for (int one_mesh : {0, 1})
      for (int kind : {kFree, kNear, kColliding, kAnywhere}) b->Args({thousand_triangles, one_mesh, kind});
  b->Unit(benchmark::kMicrosecond);
}

BENCHMARK(BM_Collides)->Apply(arguments);
BENCHMARK(BM_ClearBy10cm)->Apply(arguments);
BENCHMARK(BM_Distance)->Apply(arguments);

}  // namespace
