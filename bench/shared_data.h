#pragma once
// Where benchmarks find ../shared (third-party clips): EUGENE_SHARED_DIR, or
// the folder beside the source tree.

#include <cstdlib>
#include <filesystem>

namespace eugene::bench {

inline std::filesystem::path shared_dir() {
  const char* shared = std::getenv("EUGENE_SHARED_DIR");
  return shared ? std::filesystem::path(shared)
                : std::filesystem::path(EUGENE_SOURCE_DIR).parent_path() / "shared";
}

}  // namespace eugene::bench
