#pragma once
// An 8-bit RGB picture and its PNG form (OpenCV's codec, fixed compression
// level, so the same pixels always give the same bytes).

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace eugene::render {

struct Image {
  int width = 0, height = 0;      // [px]
  std::vector<std::uint8_t> rgb;  // row-major, top row first, 3 bytes a pixel (R, G, B)

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 0) {}
  const std::uint8_t* at(int x, int y) const {
    return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3;
  }
  std::uint8_t* at(int x, int y) { return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
  bool operator==(const Image&) const = default;
};

core::Result<std::string> encode_png(const Image& image);
// Atomic (temp + rename); kCannotWrite when the file cannot be written.
core::Result<void> write_png(const std::filesystem::path& path, const Image& image);
// kMissingInput when unreadable, kBadInput when not a decodable picture (named
// after `path`). Grey and alpha pictures become RGB.
core::Result<Image> read_png(const std::filesystem::path& path);

}  // namespace eugene::render
