// Locomotion synthesis speed for one actor: frames per second of
// animate_locomotion (weights, blending, pelvis placement, FK, foot locking,
// output clip) on the Bandai Namco library (../shared; skipped when absent).

#include <filesystem>

#include <benchmark/benchmark.h>

#include "bench/shared_data.h"

#include "locomotion/locomotion.h"
#include "locomotion/path_spec.h"

namespace {

namespace fs = std::filesystem;
using namespace eugene;

fs::path library_dir() { return bench::shared_dir() / "mocap" / "bandai-namco-2"; }

const locomotion::MotionLibrary* library() {
  static const auto library = locomotion::MotionLibrary::load(library_dir());
  return library ? &*library : nullptr;
}

// About 70 s of walking: straights, arcs both ways, an S-curve, start and stop.
const locomotion::Trajectory& trajectory() {
  static const auto trajectory = locomotion::parse_path_spec(
      "speed 1.2\nfrom_rest\nto_rest\nstraight 10\narc 4 90\nstraight 5\narc 1.5 -180\nscurve 10 2\n"
      "speed 0.8\nstraight 6\narc 2 120\nstraight 10\n",
      "bench.path", 30.0);
  return *trajectory;
}

void run(benchmark::State& state, bool foot_locking) {
  const locomotion::MotionLibrary* lib = library();
  if (!lib) return state.SkipWithError(("needs ../shared: " + library_dir().string()).c_str());
  locomotion::LocomotionSettings settings;
  settings.foot_locking = foot_locking;
  const locomotion::Trajectory& t = trajectory();
  for (auto _ : state) {
    auto result = locomotion::animate_locomotion(t, *lib, settings);
    benchmark::DoNotOptimize(result);
  }
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(t.frame_count()) * state.iterations(),
                                                  benchmark::Counter::kIsRate);
  state.counters["joints"] = lib->joint_count();
  state.counters["frames"] = t.frame_count();
  state.counters["cycles"] = static_cast<double>(lib->cycles().size());
}

void BM_Locomotion(benchmark::State& state) { run(state, true); }
void BM_LocomotionNoFootLocking(benchmark::State& state) { run(state, false); }

}  // namespace

BENCHMARK(BM_Locomotion)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LocomotionNoFootLocking)->Unit(benchmark::kMillisecond);
