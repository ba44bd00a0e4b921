#pragma once
// Private to scenes/: the reading of a scene file's parts (bodies and their
// shapes and meshes, actors, the carried object) for scene_loader.cpp, with
// the range of every number of the schema (docs/scene-format.md).

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "core/error.h"
#include "scenes/resource_path.h"
#include "scenes/scene.h"
#include "scenes/yaml_fields.h"

namespace eugene::scenes::scene_parts {

// The range of every number of the schema (docs/scene-format.md), in SI.
// Coordinates stay far below where FCL's bounding-volume arithmetic
// overflows (~1e154), and rates keep trajectories to a bounded frame count.
inline constexpr Range kCoordinate{-1e6, 1e6, " m"};
inline constexpr Range kSize{1e-6, 1e5, " m"};
inline constexpr Range kAngle{-3600.0, 3600.0, " deg"};
inline constexpr Range kMeshScale{1e-9, 1e6, ""};
inline constexpr Range kFps{1.0, 240.0, " frames/s"};
inline constexpr Range kActorRadius{0.05, 5.0, " m"};
inline constexpr Range kActorHeight{0.3, 5.0, " m"};
inline constexpr Range kGaitPhase{0.0, 1.0, " of a gait cycle"};
inline constexpr Range kSpeed{0.05, 10.0, " m/s"};
inline constexpr Range kAcceleration{0.05, 50.0, " m/s^2"};
inline constexpr Range kTurnRate{1.0, 3600.0, " deg/s"};
inline constexpr Range kTurnAcceleration{1.0, 36000.0, " deg/s^2"};
inline constexpr Range kTimeBudget{0.01, 86400.0, " s"};
inline constexpr Range kResolution{0.001, 0.5, " m"};
inline constexpr Range kFov{1.0, 170.0, " deg"};
inline constexpr std::size_t kMaxActors = 16;
// All meshes of a scene together: FCL's bounding-volume trees take some
// 700 bytes a triangle, so this keeps a scene within about 1.5 GB.
inline constexpr std::size_t kMaxSceneTriangles = 2'000'000;
// Bodies in the environment or in the carried object, and distinct mesh
// files (each imported once, in a child process) in a scene.
inline constexpr std::size_t kMaxBodies = 4096;
inline constexpr std::size_t kMaxMeshFiles = 256;

struct Loader {
  YamlContext context;
  std::filesystem::path base_dir;
  std::vector<std::filesystem::path> search_path;
  double metres_per_unit = 1.0;
  std::size_t triangles = 0;  // in the meshes read so far
  // Meshes imported so far, by resolved file, scale and up axis: a file placed
  // many times is read once.
  std::map<std::tuple<std::string, double, int>, TriangleMesh> imported;
};

core::Result<core::Transform> read_pose(Loader& loader, Fields& parent, const std::string& key,
                                        bool required);
core::Result<Body> read_body(Loader& loader, const YAML::Node& node, const std::string& path,
                             bool name_required);
core::Result<Actor> read_actor(Loader& loader, const YAML::Node& node, int index);
core::Result<CarriedObject> read_object(Loader& loader, Fields& top, const std::vector<Actor>& actors);

}  // namespace eugene::scenes::scene_parts
