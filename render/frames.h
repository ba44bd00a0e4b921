#pragma once
// Rendered frames of a scene as files: DIR/frame_0000.png ... (numbered by
// scene frame) and optionally an MP4 of the same frames at the scene's frame
// rate. What `eugene render` does after reading its input; usable by any
// stage that holds a RenderScene.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "render/render_scene.h"
#include "render/renderer.h"
#include "scenes/scene.h"

namespace eugene::render {

struct FramesRequest {
  std::vector<int> frames;  // scene frames to draw, in this order; each 0..frame_count-1
  scenes::Camera camera;    // e.g. auto_camera(scene.bounds(), aspect)
  RenderSettings settings;
  std::filesystem::path dir;                   // created when missing
  std::optional<std::filesystem::path> video;  // .mp4 (mp4v), written atomically
};

// "frame_0042.png"
std::string frame_file_name(int frame);

// kBadInput naming the first of `frames` outside 0..scene.frame_count-1.
core::Result<void> check_frames(const RenderScene& scene, const std::vector<int>& frames);

// Each PNG is written atomically. Errors: the renderer's (kInternal when EGL
// is unusable), kBadInput for a frame out of range, kCannotWrite for files.
core::Result<void> write_frames(const RenderScene& scene, const FramesRequest& request);

}  // namespace eugene::render
