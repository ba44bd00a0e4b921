// The planner's inner loop: the reduced model of a walking actor (a vertical
// cylinder, r 0.3 m, h 1.8 m) checked against furnished rooms of ~25k and
// ~160k triangles, each piece of furniture its own body (broadphase culling),
// and for comparison the same room as one mesh (FCL's BVH alone), and on the
// room's floor footprint (scenes/floor_footprint.h) as the planner does. Poses are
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

#include "bench/furniture.h"
#include "core/rng.h"
#include "scenes/collision_world.h"
#include "scenes/floor_footprint.h"

namespace {

using eugene::core::Transform;
using eugene::core::Vec3;
using namespace eugene::scenes;
using eugene::bench::add_box;
using eugene::bench::at;
using eugene::bench::furniture;

const Cylinder kActor{0.3, 1.8};
constexpr double kRoom = 10.0;  // [m] half size of the square room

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
  FloorFootprint footprint;                     // of the per-piece room, for the cylinder's height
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
  Fixture f{count, std::move(*world), FloorFootprint::build(room(detail), 0.0, kActor.height), {}};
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

// The planner's cylinder check (planning/reduced_model.cpp): the same poses
// on the room's floor footprint instead of FCL.
void BM_FootprintCollides(benchmark::State& state) {
  const auto target = static_cast<std::size_t>(state.range(0)) * 1000;
  const auto kind = static_cast<Kind>(state.range(1));
  Fixture& f = fixture(target, false);
  const auto& poses = f.poses[kind];
  std::size_t i = 0;
  for (auto _ : state) {
    const Vec3& p = poses[i].translation();
    benchmark::DoNotOptimize(f.footprint.disc_hits(eugene::core::Vec2(p.x(), p.y()), kActor.radius));
    i = (i + 1) % poses.size();
  }
  state.SetLabel(std::to_string(f.triangles / 1000) + "k tris, " +
                 std::to_string(f.footprint.polygon_count()) + " slices, " + kKindNames[kind]);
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
BENCHMARK(BM_FootprintCollides)
    ->ArgsProduct({{25, 160}, {kFree, kNear, kColliding, kAnywhere}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
