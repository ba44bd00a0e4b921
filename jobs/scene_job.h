#pragma once
// One scene made ready to run: read with the command's options, its cast
// built, its one reduced model made and checked (the carriers reach the
// object at both ends), the planner's settings derived. What `eugene plan`,
// `eugene animate` and a batch's every shot start from.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/stage.h"
#include "pipeline/cast.h"
#include "planning/planner.h"
#include "planning/reduced_model.h"
#include "scenes/scene.h"

namespace eugene::jobs {

struct JobOptions {
  std::vector<std::filesystem::path> search_path;  // for package:// and model:// meshes
  std::optional<std::filesystem::path> roadmap;    // loaded when it matches, saved after
  std::optional<double> time_budget;               // [s] instead of the scene's planning.time_budget
  std::optional<std::uint64_t> seed;               // instead of the scene's seed
  // Grow the roadmap to the Visibility PRM's stop rule (a roadmap for many
  // queries) instead of stopping once start and goal are joined.
  bool full_roadmap = false;
};

struct SceneJob {
  scenes::Scene scene;
  std::string scene_hash;  // FNV-1a of the scene file's bytes, hex
  pipeline::Cast cast;
  std::shared_ptr<const planning::ReducedModel> model;
  planning::PlannerSettings planner;
};

// Checks the roadmap option before any work (check_inputs), then reads the
// scene file, builds the cast (progress "scene") and the reduced model.
core::Result<SceneJob> load_scene_job(const std::filesystem::path& scene_file, const JobOptions& options,
                                      core::StageContext& context);

// What load_scene_job refuses before reading anything: a --roadmap that is
// not a roadmap, or is the scene file itself.
core::Result<void> check_inputs(const std::filesystem::path& scene_file, const JobOptions& options);

}  // namespace eugene::jobs
