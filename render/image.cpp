#include "render/image.h"

#include <cstring>
#include <exception>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/files.h"

namespace eugene::render {

core::Result<std::string> encode_png(const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3)
    return core::fail(core::ErrorCode::kInternal, "png: image size does not match its pixels");
  try {
    // OpenCV wants BGR; the const_cast is safe, the Mat is only read.
    const cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    std::vector<unsigned char> png;
    if (!cv::imencode(".png", bgr, png, {cv::IMWRITE_PNG_COMPRESSION, 6}))
      return core::fail(core::ErrorCode::kInternal, "png: encoding failed");
    return std::string(png.begin(), png.end());
  } catch (const std::exception& e) {
    return core::fail(core::ErrorCode::kInternal, std::string("png: OpenCV failed: ") + e.what());
  }
}

core::Result<void> write_png(const std::filesystem::path& path, const Image& image) {
  auto png = encode_png(image);
  if (!png) return std::unexpected(png.error());
  return core::write_file_atomic(path, *png);
}

core::Result<Image> read_png(const std::filesystem::path& path) {
  // Larger than any frame Eugene writes (8k x 8k RGB compresses far below this).
  constexpr std::size_t kMaxBytes = 512u << 20;
  auto bytes = core::read_file(path, kMaxBytes);
  if (!bytes) return std::unexpected(bytes.error());
  try {
    const cv::Mat raw(1, static_cast<int>(bytes->size()), CV_8UC1, bytes->data());
    const cv::Mat bgr = cv::imdecode(raw, cv::IMREAD_COLOR);
    if (bgr.empty() || bgr.depth() != CV_8U)
      return core::fail(core::ErrorCode::kBadInput, "not a readable 8-bit picture", path.string());
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    Image image(rgb.cols, rgb.rows);
    for (int y = 0; y < rgb.rows; ++y)
      std::memcpy(image.at(0, y), rgb.ptr(y), static_cast<std::size_t>(rgb.cols) * 3);
    return image;
  } catch (const std::exception& e) {
    return core::fail(core::ErrorCode::kBadInput, std::string("cannot decode picture: ") + e.what(),
                      path.string());
  }
}

}  // namespace eugene::render
