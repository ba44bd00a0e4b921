#pragma once
// A stable 64-bit content hash (FNV-1a): the same bytes give the same value
// on every machine and library, for file keys and provenance, not security.

#include <cstdint>
#include <string_view>

namespace eugene::core {

inline std::uint64_t fnv1a(std::string_view bytes, std::uint64_t h = 0xcbf29ce484222325ULL) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace eugene::core
