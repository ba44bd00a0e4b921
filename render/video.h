#pragma once
// MP4 (MPEG-4 part 2, fourcc mp4v) through OpenCV's video writer, written to a
// temporary name beside the output and renamed by finish(), so a failed run
// leaves no partial video.

#include <filesystem>
#include <memory>

#include "core/error.h"
#include "render/image.h"

namespace eugene::render {

class VideoFile {
 public:
  // kInternal when OpenCV has no backend that writes mp4v (built without
  // FFmpeg/GStreamer), kCannotWrite when the file cannot be created.
  static core::Result<VideoFile> open(const std::filesystem::path& path, int width, int height, double fps);

  VideoFile(VideoFile&&) noexcept;
  VideoFile& operator=(VideoFile&&) noexcept;
  ~VideoFile();  // an unfinished video is deleted

  core::Result<void> add(const Image& frame);  // same size as opened
  core::Result<void> finish();                 // closes and renames into place

 private:
  struct State;
  explicit VideoFile(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace eugene::render
