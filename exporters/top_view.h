#pragma once
// A top view of a planning problem and its answer, for people reading a plan:
// the environment's footprints shaded by height, the roadmap's edges, each
// actor's path with its cylinder drawn at intervals, and the carried object's
// footprint along the way. Rendered with OpenCV into PNG bytes; the same
// inputs give the same bytes. Exporters do not see the planner: callers pass
// plain polylines.

#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/geometry.h"
#include "scenes/scene.h"

namespace eugene::exporters {

struct TopViewPath {
  std::vector<core::Vec2> points;  // [m, world floor] one per frame
  std::vector<double> headings;    // [rad] same length as points (may be empty)
  double radius = 0.3;             // [m] the actor's cylinder
};

struct TopViewContent {
  std::vector<std::pair<core::Vec2, core::Vec2>> roadmap_edges;  // [m, world floor] of the first actor
  std::vector<TopViewPath> actors;
  std::vector<core::Transform> object_poses;  // object → world [m], one per frame (may be empty)
};

struct TopViewSettings {
  int width = 1200;         // [px] 320..8000; the height follows the scene's aspect
  int cylinder_every = 15;  // [frames] between drawn cylinders
  std::string title;
};

core::Result<std::string> render_top_view(const scenes::Scene& scene, const TopViewContent& content,
                                          const TopViewSettings& settings = {});
core::Result<void> save_top_view(const std::filesystem::path& path, const scenes::Scene& scene,
                                 const TopViewContent& content, const TopViewSettings& settings = {});

}  // namespace eugene::exporters
