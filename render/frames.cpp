#include "render/frames.h"

#include <cstdio>
#include <system_error>

#include "render/video.h"

namespace eugene::render {

std::string frame_file_name(int frame) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d.png", frame);
  return name;
}

core::Result<void> check_frames(const RenderScene& scene, const std::vector<int>& frames) {
  for (int frame : frames)
    if (frame < 0 || frame >= scene.frame_count)
      return core::fail(core::ErrorCode::kBadInput, "render: frame " + std::to_string(frame) +
                                                        " is outside 0.." +
                                                        std::to_string(scene.frame_count - 1));
  return {};
}

core::Result<void> write_frames(const RenderScene& scene, const FramesRequest& request) {
  if (auto checked = check_frames(scene, request.frames); !checked) return checked;
  auto renderer = Renderer::create(request.settings);
  if (!renderer) return std::unexpected(renderer.error());
  std::error_code error;
  std::filesystem::create_directories(request.dir, error);
  if (error)
    return core::fail(core::ErrorCode::kCannotWrite, "cannot create the folder: " + error.message(),
                      request.dir.string());
  std::optional<VideoFile> video;
  if (request.video) {
    auto opened = VideoFile::open(*request.video, request.settings.width, request.settings.height, scene.fps);
    if (!opened) return std::unexpected(opened.error());
    video = std::move(*opened);
  }
  for (int frame : request.frames) {
    auto image = renderer->render(scene, frame, request.camera);
    if (!image) return std::unexpected(image.error());
    if (auto written = write_png(request.dir / frame_file_name(frame), *image); !written) return written;
    if (video)
      if (auto added = video->add(*image); !added) return added;
  }
  if (video) return video->finish();
  return {};
}

}  // namespace eugene::render
