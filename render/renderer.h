#pragma once
// Offscreen frame renderer: OpenGL 3.3 core over EGL without any window
// system (EGL_PLATFORM_SURFACELESS_MESA: Mesa's llvmpipe on a CPU-only
// machine, the GPU driver on a render node; same code). Draws shaded meshes
// (Lambert with a soft "wrapped" key light, a fill light and a sky/ground
// ambient; one colour per material; the lights follow the camera, so every
// view is lit alike), a floor plane at z = 0 with a 1 m grid drawn over
// coplanar floor bodies, 4x multisampled into a framebuffer object, read
// back as RGB8.
//
// Deterministic: nothing depends on time or threads; llvmpipe gives the same
// pixels for the same input at any LP_NUM_THREADS (tested).
//
// Camera: scenes::Camera (eye, target [m, world], vertical fov [rad]), Z up
// on screen. auto_camera() frames a scene's bounds by a fixed rule.

#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/error.h"
#include "exporters/colour.h"
#include "render/image.h"
#include "render/render_scene.h"
#include "scenes/scene.h"

namespace eugene::render {

// The floor and the sky are drawn unlit, so an empty scene shows exactly
// these colours (and blends of them along grid lines and the horizon).
struct RenderStyle {
  exporters::Rgb sky{205, 218, 232};
  exporters::Rgb floor{178, 178, 172};
  exporters::Rgb grid{138, 138, 134};
  exporters::Rgb environment{186, 168, 146};
  exporters::Rgb actor{226, 122, 64};
  exporters::Rgb object{64, 124, 200};
};

struct RenderSettings {
  int width = 1280, height = 720;  // [px] 16..8192 each
  int samples = 4;                 // multisampling, 1 = none (clamped to what the driver offers)
  RenderStyle style;
};

// Near and far clipping distances [m]: 0.05 and 1000 m for views up to 20 m
// from their target, scaled with the distance beyond (a model in millimetres
// stays visible).
std::pair<double, double> clip_planes(const scenes::Camera& camera);

// World -> clip space for `camera` at width/height `aspect` (OpenGL
// conventions: looking down -Z in eye space, depth -1..1).
Eigen::Matrix4d view_projection(const scenes::Camera& camera, double aspect);

// The pixel (x right, y down, [px] continuous, pixel centres at +0.5) where a
// world point [m, world] appears, nullopt when behind the camera.
std::optional<Eigen::Vector2d> project(const scenes::Camera& camera, int width, int height,
                                       const core::Vec3& point);

// The framing rule: look at the centre of `bounds` from the direction at
// azimuth -60° (from +X toward +Y: ahead of and to the right of a walker
// heading +X) and 20° above the horizontal, vertical fov 40°, from the
// distance at which the bounds' enclosing sphere fits both the vertical and
// the horizontal field with 10 % margin. Empty bounds frame a 2 m sphere
// around (0, 0, 1).
scenes::Camera auto_camera(const Bounds& bounds, double aspect);

class Renderer {
 public:
  // Creates the EGL display, context and framebuffers. kInternal naming the
  // step that failed (no EGL display, no config, no 3.3 core context,
  // incomplete framebuffer, shader compile) — never a crash.
  static core::Result<Renderer> create(const RenderSettings& settings);

  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  ~Renderer();

  // One picture of `meshes` [m, world] seen by `camera`.
  core::Result<Image> render(const std::vector<const RenderMesh*>& meshes, const scenes::Camera& camera);
  // The scene's fixed meshes and its skinned and rigid meshes posed at `frame`.
  core::Result<Image> render(const RenderScene& scene, int frame, const scenes::Camera& camera);

  const RenderSettings& settings() const { return settings_; }

 private:
  struct Gl;
  Renderer(RenderSettings settings, std::unique_ptr<Gl> gl);
  RenderSettings settings_;
  std::unique_ptr<Gl> gl_;
};

}  // namespace eugene::render
