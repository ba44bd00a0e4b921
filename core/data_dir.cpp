#include "core/data_dir.h"

#include <cstdlib>
#include <system_error>

namespace eugene::core {

std::filesystem::path data_dir() {
  namespace fs = std::filesystem;
  if (const char* given = std::getenv("EUGENE_DATA_DIR"); given != nullptr && *given != '\0') return given;
  std::error_code ec;
  const fs::path executable = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  for (fs::path dir = executable.parent_path(); !dir.empty(); dir = dir.parent_path()) {
    if (fs::is_directory(dir / "share" / "eugene", ec)) return dir / "share" / "eugene";
    if (dir == dir.root_path()) break;
  }
  return {};
}

}  // namespace eugene::core
