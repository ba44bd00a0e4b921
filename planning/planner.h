#pragma once
// The planning stage (thesis 4.3.3.1, Algorithm 4.1's ComputePath): learn (or
// load) a Visibility PRM roadmap of the reduced model, connect the scene's
// start and goal, search it with A*, shortcut the path. "No path" is a value
// with its reason, not an error. Failure recovery searches again with some
// roadmap edges (or shortcut stretches) forbidden.
//
// Determinism: every random draw comes from core::Rng streams of the scene's
// seed; the clock is read only to stop learning at the time budget and to
// report stage timings, so with a large enough budget a seed always gives the
// same roadmap and path.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/stage.h"
#include "planning/local_path.h"
#include "planning/reach.h"
#include "planning/reduced_model.h"
#include "planning/roadmap.h"
#include "planning/visibility_prm.h"
#include "scenes/scene.h"

namespace eugene::planning {

struct PlannerSettings {
  // Steering and cost; `resolution` is taken from the scene's planning.resolution.
  PathSettings path;
  ModelSettings model;
  SamplerSettings sampler;
  int links_per_component = 2;  // see LearnSettings
  int query_links_per_component = 4;
  double cycle_ratio = 3.0;
  int shortcut_rounds = 80;  // random waypoint pairs tried
  // Learning passes (each until stop_after useless samples) while the start
  // and goal share a component but no forward-only route joins them; with
  // learn_until_connected, passes go on while they add nodes (within the
  // time budget and max_nodes) instead.
  int learning_rounds = 4;
  // Stop learning as soon as the goal is reachable from the start (a single
  // query) instead of at the Visibility PRM criterion (a reusable roadmap).
  bool learn_until_connected = false;
  // Where the roadmap is loaded from and saved to; empty for neither.
  std::filesystem::path roadmap_file;
  std::string validate() const;
};

// A path of the reduced model: waypoints joined by local paths.
struct PlannedPath {
  std::vector<Configuration> waypoints;  // start first, goal last
  std::vector<int> nodes;                // roadmap node of each waypoint
  std::vector<LocalPath> pieces;         // waypoints[i] → waypoints[i + 1]
  double cost = 0.0;                     // [m] Σ piece costs
};

struct PlanOutcome {
  bool found = false;
  std::string reason;        // why there is no path, when !found
  PlannedPath roadmap_path;  // as searched on the roadmap
  PlannedPath path;          // after shortcutting: the result
  RoadmapStats roadmap;
  LearnReport learning;
  // "learnt", "loaded", or why a file was not used ("rebuilt: scene changed").
  std::string roadmap_note;
};

// Stage timings go to the context's rows "roadmap_load", "roadmap_learning"
// (linking start and goal, and any learning) and "path" (A* and shortcut).
class Planner {
 public:
  // On the run's one model of the scene. kBadInput when settings or the
  // scene's planning section are unusable.
  static core::Result<Planner> make(std::shared_ptr<const ReducedModel> model,
                                    const PlannerSettings& settings = {});
  // A planner on its own model of the scene (tests, benchmarks).
  static core::Result<Planner> make(const scenes::Scene& scene, std::vector<ReachModel> reach,
                                    const PlannerSettings& settings = {});
  Planner(Planner&&) noexcept;
  Planner& operator=(Planner&&) noexcept;
  ~Planner();

  // Learn (or load and, when needed, extend) the roadmap, query, shortcut.
  // Saves the roadmap when a file is set (kCannotWrite when that fails).
  // Every random draw comes from streams of `seed` (DESIGN §3).
  core::Result<PlanOutcome> plan(std::uint64_t seed, core::StageContext& context);
  core::Result<PlanOutcome> plan(std::uint64_t seed);  // timings discarded
  // Failure recovery: search the current roadmap again from the last plan's
  // start to its goal without the forbidden directed node pairs (roadmap
  // edges, or the ends of a shortcut piece, which the shortcut then avoids);
  // when no route is left, learning resumes until one exists or it stops.
  core::Result<PlanOutcome> replan(const Forbidden& forbidden, std::uint64_t seed,
                                   core::StageContext& context);
  core::Result<PlanOutcome> replan(const Forbidden& forbidden, std::uint64_t seed);

  const Roadmap& roadmap() const;
  const ReducedModel& model() const;
  ModelData& data();  // the planner's working data on the model
  const LearnSettings& learn_settings() const;

 private:
  struct Impl;
  explicit Planner(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Every reach model of the scene's actors set to ReachModel::human_default().
std::vector<ReachModel> default_reach(const scenes::Scene& scene);

}  // namespace eugene::planning
