// Roadmap files past their checksum: the input becomes the body of a file
// with the right magic, version, key and FNV-1a checksum, so the fuzzer
// explores the node and edge parsing behind them (a forger can do the same).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/hash.h"
#include "planning/roadmap_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr std::uint64_t kKey = 0x0123456789abcdefULL;
  std::string file("EUGRMAP\0", 8);
  const std::uint32_t version = eugene::planning::kRoadmapFormatVersion;
  file.append(reinterpret_cast<const char*>(&version), 4);
  file.append(reinterpret_cast<const char*>(&kKey), 8);
  file.append(reinterpret_cast<const char*>(data), size);
  const std::uint64_t checksum = eugene::core::fnv1a(file);
  file.append(reinterpret_cast<const char*>(&checksum), 8);
  const int actors = size > 0 ? 1 + data[0] % 3 : 1;
  (void)eugene::planning::parse_roadmap(file, kKey, actors);
  return 0;
}
