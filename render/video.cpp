#include "render/video.h"

#include <cstring>
#include <exception>
#include <string>
#include <system_error>

#include "core/files.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace eugene::render {

struct VideoFile::State {
  std::filesystem::path path, temporary;
  int width = 0, height = 0;
  cv::VideoWriter writer;
  bool finished = false;

  ~State() {
    if (finished) return;
    writer.release();
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
  }
};

VideoFile::VideoFile(std::unique_ptr<State> state) : state_(std::move(state)) {}
VideoFile::VideoFile(VideoFile&&) noexcept = default;
VideoFile& VideoFile::operator=(VideoFile&&) noexcept = default;
VideoFile::~VideoFile() = default;

core::Result<VideoFile> VideoFile::open(const std::filesystem::path& path, int width, int height,
                                        double fps) {
  if (auto usable = core::check_output_file(path); !usable) return std::unexpected(usable.error());
  auto state = std::make_unique<State>();
  state->path = path;
  state->width = width;
  state->height = height;
  const std::filesystem::path folder = path.parent_path().empty() ? "." : path.parent_path();
  if (!std::filesystem::is_directory(folder))
    return core::fail(core::ErrorCode::kCannotWrite,
                      "video: no folder " + folder.string() + " for " + path.string());
  // The container is chosen from the extension, so the temporary keeps it.
  auto temporary = core::create_temporary(folder, path.stem().string(), path.extension().string());
  if (!temporary) return std::unexpected(temporary.error());
  state->temporary = *temporary;
  try {
    // FFmpeg only: other backends (GStreamer) would be tried first and print noise.
    if (!state->writer.open(state->temporary.string(), cv::CAP_FFMPEG,
                            cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, cv::Size(width, height), true))
      return core::fail(core::ErrorCode::kInternal, "video: OpenCV's FFmpeg backend cannot write mp4v to " +
                                                        path.string() + " (OpenCV built without FFmpeg?)");
  } catch (const std::exception& e) {
    return core::fail(core::ErrorCode::kInternal, std::string("video: OpenCV failed: ") + e.what());
  }
  return VideoFile(std::move(state));
}

core::Result<void> VideoFile::add(const Image& frame) {
  if (frame.width != state_->width || frame.height != state_->height)
    return core::fail(core::ErrorCode::kInternal, "video: frame size differs from the video's");
  try {
    const cv::Mat rgb(frame.height, frame.width, CV_8UC3, const_cast<std::uint8_t*>(frame.rgb.data()));
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    state_->writer.write(bgr);
  } catch (const std::exception& e) {
    return core::fail(core::ErrorCode::kInternal, std::string("video: OpenCV failed: ") + e.what());
  }
  return {};
}

core::Result<void> VideoFile::finish() {
  state_->writer.release();
  if (auto usable = core::check_output_file(state_->path); !usable) return usable;
  std::error_code error;
  std::filesystem::rename(state_->temporary, state_->path, error);
  if (error)
    return core::fail(core::ErrorCode::kCannotWrite,
                      "video: cannot write " + state_->path.string() + ": " + error.message());
  state_->finished = true;
  return {};
}

}  // namespace eugene::render
