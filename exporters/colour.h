#pragma once
// An 8-bit sRGB colour, the vocabulary of every picture Eugene draws (plots,
// top views, rendered frames).

#include <cstdint>

namespace eugene::exporters {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

}  // namespace eugene::exporters
