#pragma once
// Roadmap files: a roadmap learnt once for an environment is saved and later
// queries load it (DESIGN §4 "Roadmap"). A file is only trusted when its
// format version and its key — a hash of everything that decides which
// configurations and local paths are valid and how the roadmap was grown —
// match; otherwise it is rebuilt, never patched.
//
// Format (all integers and doubles little-endian, doubles IEEE-754 binary64):
//   8 bytes   magic "EUGRMAP\0"
//   u32       format version (kRoadmapFormatVersion)
//   u64       key (roadmap_key)
//   u32 × 3   actor count A, node count N, edge count E
//   N nodes   u8 kind (NodeKind), A × (x, y, θ) f64, object position (x, y, z) f64,
//             object rotation quaternion (w, x, y, z) f64
//   E edges   u32 from, u32 to, f64 cost
//   u64       FNV-1a 64 checksum of every byte before it

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "core/error.h"
#include "planning/roadmap.h"
#include "planning/visibility_prm.h"

namespace eugene::planning {

inline constexpr std::uint32_t kRoadmapFormatVersion = 2;

// Hash of the scene's static geometry (environment bodies: names, shapes,
// meshes, poses), the actors' cylinders, the object's parts and constraint,
// the grasps, the reach models, the model settings and the learning settings.
// Starts and goals are not part of it: a roadmap serves any query.
std::uint64_t roadmap_key(const ReducedModel& model, const LearnSettings& settings);

// Whether a roadmap may be written at `file`, for commands to ask before any
// work: it must be absent, empty, or a file that starts with the magic (an
// earlier roadmap of Eugene's, corrupt or not). Anything else — a scene, a
// device, a folder, a link — is kCannotWrite, so --roadmap never destroys
// what it names.
core::Result<void> check_roadmap_target(const std::filesystem::path& file);

// After check_roadmap_target, atomically.
core::Result<void> save_roadmap(const std::filesystem::path& file, const Roadmap& roadmap, std::uint64_t key);

struct LoadedRoadmap {
  std::optional<Roadmap> roadmap;  // absent when it must be rebuilt
  // Why it was not used: "rebuilt: no roadmap file", "rebuilt: scene changed",
  // "rebuilt: corrupt file (...)", "rebuilt: format version N"; empty when loaded.
  std::string note;
};
LoadedRoadmap load_roadmap(const std::filesystem::path& file, std::uint64_t key, int actor_count);
// The same from the file's bytes.
LoadedRoadmap parse_roadmap(std::string_view bytes, std::uint64_t key, int actor_count);

}  // namespace eugene::planning
