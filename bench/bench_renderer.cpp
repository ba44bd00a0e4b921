// Frame renderer speed (issue 6 asks for the render time per frame at
// 1280x720): the mannequin walking past a few boxes, drawn by
// render::Renderer (Mesa llvmpipe without a GPU), with and without PNG
// encoding. Each iteration renders the next frame of the 60-frame walk.

#include <filesystem>

#include <benchmark/benchmark.h>

#include "mocap/bvh.h"
#include "mocap/roles.h"
#include "render/render_scene.h"
#include "render/renderer.h"

namespace {

using namespace eugene;
using core::Transform;
using core::Vec3;

struct Walk {
  mocap::Clip clip;
  render::RenderScene scene;
  bool ok = false;
};

const Walk& walk() {
  static const Walk w = [] {
    Walk out;
    auto read = mocap::read_bvh(std::filesystem::path(EUGENE_SOURCE_DIR) / "assets" / "motion" /
                                "walk_v100_straight.bvh");
    if (!read) return out;
    out.clip = std::move(read->clip);
    out.clip.frames.resize(60);
    auto roles = mocap::find_roles(out.clip.skeleton);
    if (!roles) return out;
    auto mesh =
        exporters::fit_body_mesh(out.clip.skeleton, *roles, exporters::choose_bind_pose(out.clip, *roles));
    if (!mesh) return out;
    exporters::ExportScene scene;
    scene.fps = out.clip.fps;
    scene.actors.push_back({"walker", &out.clip.skeleton, &out.clip, *mesh});
    scene.environment.push_back(
        {"crate", scenes::Box{Vec3(0.3, 0.3, 0.4)}, Transform(Eigen::Translation3d(1.0, 1.2, 0.4))});
    scene.environment.push_back(
        {"pillar", scenes::Cylinder{0.15, 1.6}, Transform(Eigen::Translation3d(-0.6, 0.9, 0.8))});
    auto render_scene = render::from_export(scene);
    if (!render_scene) return out;
    out.scene = std::move(*render_scene);
    out.ok = true;
    return out;
  }();
  return w;
}

void render(benchmark::State& state, bool png) {
  const Walk& w = walk();
  if (!w.ok) return state.SkipWithError("cannot build the walk scene");
  render::RenderSettings settings;
  settings.width = static_cast<int>(state.range(0));
  settings.height = static_cast<int>(state.range(1));
  auto renderer = render::Renderer::create(settings);
  if (!renderer) return state.SkipWithError(renderer.error().what().c_str());
  const scenes::Camera camera =
      render::auto_camera(w.scene.bounds(), static_cast<double>(settings.width) / settings.height);
  int frame = 0;
  for (auto _ : state) {
    auto image = renderer->render(w.scene, frame++ % w.scene.frame_count, camera);
    if (!image) return state.SkipWithError(image.error().what().c_str());
    if (png) {
      auto bytes = render::encode_png(*image);
      benchmark::DoNotOptimize(bytes);
    }
    benchmark::DoNotOptimize(image);
  }
}

void BM_RenderFrame(benchmark::State& state) { render(state, false); }
void BM_RenderFramePng(benchmark::State& state) { render(state, true); }

BENCHMARK(BM_RenderFrame)->Args({1280, 720})->Args({320, 240})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderFramePng)->Args({1280, 720})->Args({320, 240})->Unit(benchmark::kMillisecond);

}  // namespace
