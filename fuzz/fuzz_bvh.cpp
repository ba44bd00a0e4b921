// BVH text of any shape: refused or read, never a crash or an unbounded allocation.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "mocap/bvh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  eugene::mocap::BvhReadOptions options;
  options.limits.max_frames = 10'000;  // keeps each input's work small; the limits themselves are tested
  (void)eugene::mocap::parse_bvh(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.bvh",
                                 options);
  return 0;
}
