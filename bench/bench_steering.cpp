// Steering methods per call (DESIGN §4): Bézier steer + collision sampling for
// walking actors, Reeds–Shepp shortest path, and OMPL 1.5.2's Reeds–Shepp
// distance as the peer. Inputs are drawn once from a fixed seed, outside the timing.

#include <vector>

#include <benchmark/benchmark.h>
#ifdef EUGENE_WITH_OMPL
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#endif

#include "core/geometry.h"
#include "core/rng.h"
#include "planning/bezier_steering.h"
#include "planning/reeds_shepp.h"

namespace {

using eugene::core::kPi;
using eugene::planning::Pose2;

struct Pair {
  Pose2 from, to;
};

// Random pairs in a 10 m square, like roadmap neighbours in a room.
std::vector<Pair> random_pairs(int count) {
  eugene::core::Rng rng(99);
  std::vector<Pair> pairs;
  for (int i = 0; i < count; ++i) {
    pairs.push_back({{rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-kPi, kPi)},
                     {rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-kPi, kPi)}});
  }
  return pairs;
}

const std::vector<Pair>& pairs() {
  static const std::vector<Pair> kPairs = random_pairs(1024);
  return kPairs;
}

void BM_BezierSteerAndSample(benchmark::State& state) {
  const eugene::planning::BezierSettings settings{.kappa_max = 2.0};
  std::size_t i = 0;
  int found = 0;
  for (auto _ : state) {
    const Pair& p = pairs()[i++ % pairs().size()];
    const auto curve = eugene::planning::steer_bezier(p.from, p.to, settings);
    if (curve) {
      ++found;
      benchmark::DoNotOptimize(curve->sample(0.05));
    }
  }
  state.counters["found"] = benchmark::Counter(found, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_BezierSteerAndSample);

void BM_BezierSampleOnly(benchmark::State& state) {
  const auto curve = eugene::planning::steer_bezier({0, 0, 0}, {4, 2, kPi / 2}, {});
  for (auto _ : state) benchmark::DoNotOptimize(curve->sample(0.05));
  state.counters["points"] = static_cast<double>(curve->sample(0.05).size());
}
BENCHMARK(BM_BezierSampleOnly);

void BM_ReedsSheppShortest(benchmark::State& state) {
  std::size_t i = 0;
  for (auto _ : state) {
    const Pair& p = pairs()[i++ % pairs().size()];
    benchmark::DoNotOptimize(eugene::planning::reeds_shepp_shortest(p.from, p.to, 1.0));
  }
}
BENCHMARK(BM_ReedsSheppShortest);

#ifdef EUGENE_WITH_OMPL
void BM_OmplReedsSheppDistance(benchmark::State& state) {
  namespace ob = ompl::base;
  ob::ReedsSheppStateSpace space(1.0);
  std::vector<ob::State*> from, to;
  for (const Pair& p : pairs()) {
    from.push_back(space.allocState());
    to.push_back(space.allocState());
    from.back()->as<ob::SE2StateSpace::StateType>()->setXY(p.from.x, p.from.y);
    from.back()->as<ob::SE2StateSpace::StateType>()->setYaw(p.from.theta);
    to.back()->as<ob::SE2StateSpace::StateType>()->setXY(p.to.x, p.to.y);
    to.back()->as<ob::SE2StateSpace::StateType>()->setYaw(p.to.theta);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % pairs().size();
    benchmark::DoNotOptimize(space.distance(from[k], to[k]));
  }
  for (std::size_t k = 0; k < from.size(); ++k) {
    space.freeState(from[k]);
    space.freeState(to[k]);
  }
}
BENCHMARK(BM_OmplReedsSheppDistance);
#endif

}  // namespace
