#include "jobs/builtin_scenes.h"

#include <system_error>

#include "core/data_dir.h"

namespace eugene::jobs {

std::filesystem::path scene_file(const std::string& name) {
  const std::filesystem::path file = name;
  std::error_code ec;
  if (file.extension().empty() && !name.contains('/') && !std::filesystem::is_regular_file(file, ec))
    return core::data_dir() / "assets" / "scenes" / (name + ".yaml");
  return file;
}

}  // namespace eugene::jobs
