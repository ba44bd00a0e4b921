// BVH parse throughput and forward kinematics speed on a Bandai Namco clip
// (../shared; the benchmarks report an error and skip when it is absent).

#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>

#include "bench/shared_data.h"

#include "core/files.h"
#include "mocap/bvh.h"

namespace {

namespace fs = std::filesystem;
using namespace eugene;

fs::path shared_clip() {
  return bench::shared_dir() / "mocap" / "bandai-namco-2" / "dataset-2_walk_elderly_004.bvh";
}

const std::string* clip_text() {
  static const auto text = core::read_file(shared_clip(), 1u << 26);
  return text ? &*text : nullptr;
}

const mocap::Clip* clip() {
  static const auto clip = clip_text() ? mocap::parse_bvh(*clip_text(), shared_clip().string())
                                       : core::Result<mocap::BvhClip>(std::unexpected(core::Error{}));
  return clip ? &clip->clip : nullptr;
}

void BM_ParseBvh(benchmark::State& state) {
  const std::string* text = clip_text();
  if (!text) return state.SkipWithError(("needs ../shared: " + shared_clip().string()).c_str());
  for (auto _ : state) {
    auto result = mocap::parse_bvh(*text, "bench.bvh");
    benchmark::DoNotOptimize(result);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text->size()));
  state.counters["frames"] = static_cast<double>(clip() ? clip()->frame_count() : 0);
}

void BM_WriteBvh(benchmark::State& state) {
  const mocap::Clip* c = clip();
  if (!c) return state.SkipWithError(("needs ../shared: " + shared_clip().string()).c_str());
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string text = mocap::write_bvh(*c);
    bytes += text.size();
    benchmark::DoNotOptimize(text.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}

void BM_ForwardKinematics(benchmark::State& state) {
  const mocap::Clip* c = clip();
  if (!c) return state.SkipWithError(("needs ../shared: " + shared_clip().string()).c_str());
  std::vector<core::Transform> world;
  std::size_t f = 0;
  for (auto _ : state) {
    mocap::forward_kinematics(c->skeleton, c->frames[f], world);
    benchmark::DoNotOptimize(world.data());
    f = (f + 1) % c->frames.size();
  }
  state.counters["poses/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_JointPositions(benchmark::State& state) {
  const mocap::Clip* c = clip();
  if (!c) return state.SkipWithError(("needs ../shared: " + shared_clip().string()).c_str());
  std::vector<core::Vec3> positions;
  std::size_t f = 0;
  for (auto _ : state) {
    mocap::joint_positions(c->skeleton, c->frames[f], positions);
    benchmark::DoNotOptimize(positions.data());
    f = (f + 1) % c->frames.size();
  }
  state.counters["poses/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_ParseBvh)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteBvh)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ForwardKinematics);
BENCHMARK(BM_JointPositions);

}  // namespace
