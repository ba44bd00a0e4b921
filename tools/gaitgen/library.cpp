#include "tools/gaitgen/library.h"

#include <system_error>

#include "mocap/bvh.h"
#include "tools/gaitgen/gait_model.h"

namespace eugene::gaitgen {

namespace fs = std::filesystem;

core::Result<std::vector<fs::path>> write_library(const fs::path& assets) {
  std::error_code error;
  for (const char* sub : {"motion", "mannequin"}) {
    fs::create_directories(assets / sub, error);
    if (error) {
      return core::fail(core::ErrorCode::kCannotWrite, "cannot create directory: " + error.message(),
                        (assets / sub).string());
    }
  }
  const MannequinDims dims = mannequin_dims();
  std::vector<fs::path> written;
  for (const WalkSpec& spec : default_library()) {
    auto clip = generate_walk(spec, dims);
    if (!clip) return std::unexpected(clip.error());
    const fs::path path = assets / "motion" / (spec.name + ".bvh");
    if (auto saved = mocap::save_bvh(path, *clip); !saved) return std::unexpected(saved.error());
    written.push_back(path);
  }
  const fs::path rest = assets / "mannequin" / "mannequin.bvh";
  if (auto saved = mocap::save_bvh(rest, rest_clip(dims)); !saved) return std::unexpected(saved.error());
  written.push_back(rest);
  return written;
}

}  // namespace eugene::gaitgen
