// Velocity space queries (locate + barycentric weights, or projection onto the
// hull) as the locomotion controller issues them once per gait cycle or frame.
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "core/rng.h"
#include "locomotion/velocity_space.h"

namespace {

using eugene::locomotion::VelocityPoint;
using eugene::locomotion::VelocitySpace;

// `cycles` points of a mirrored walking library: 0.4–1.8 m/s, ±1.2 rad/s.
std::vector<VelocityPoint> library(int cycles) {
  eugene::core::Rng rng(42);
  std::vector<VelocityPoint> points;
  for (int i = 0; i < cycles / 2; ++i) {
    const double v = rng.uniform(0.4, 1.8), omega = rng.uniform(0.0, 1.2);
    points.push_back({2 * i, v, omega, "cycle " + std::to_string(i)});
    points.push_back({2 * i + 1, v, -omega, "cycle " + std::to_string(i) + " mirrored"});
  }
  return points;
}

// Queries over a box; `margin` [m/s, rad/s] beyond the library's range puts some outside the hull.
std::vector<eugene::core::Vec2> queries(double margin) {
  eugene::core::Rng rng(7);
  std::vector<eugene::core::Vec2> out;
  for (int i = 0; i < 4096; ++i)
    out.emplace_back(rng.uniform(0.4 - margin, 1.8 + margin), rng.uniform(-1.2 - margin, 1.2 + margin));
  return out;
}

void run_queries(benchmark::State& state, double margin) {
  const auto space = VelocitySpace::build(library(static_cast<int>(state.range(0))));
  if (!space) {
    state.SkipWithError(space.error().message.c_str());
    return;
  }
  const auto qs = queries(margin);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& q = qs[i++ % qs.size()];
    benchmark::DoNotOptimize(space->query(q.x(), q.y()));
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_QueryInsideMostly(benchmark::State& state) { run_queries(state, 0.0); }
void BM_QueryHalfOutside(benchmark::State& state) { run_queries(state, 0.6); }

void BM_Build(benchmark::State& state) {
  const auto points = library(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(VelocitySpace::build(points));
}

BENCHMARK(BM_QueryInsideMostly)->Arg(40)->Arg(400);
BENCHMARK(BM_QueryHalfOutside)->Arg(40)->Arg(400);
BENCHMARK(BM_Build)->Arg(40)->Arg(400);

}  // namespace
