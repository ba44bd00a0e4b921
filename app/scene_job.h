#pragma once
// What `eugene plan` and `eugene animate` share: reading the scene with the
// command line's search path and roadmap options, loading the cast, the plan
// stage's JSON, and progress lines on stderr.

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "app/args.h"
#include "core/error.h"
#include "pipeline/cast.h"
#include "planning/planner.h"
#include "planning/timing.h"
#include "scenes/scene.h"

namespace eugene::app {

// Progress on stderr: a line per stage, or one JSON object per line for farms.
class Progress {
 public:
  enum class Mode { kText, kJson, kQuiet };
  explicit Progress(const Args& args);
  void stage(const std::string& name, const std::string& detail = {}) const;
  bool quiet() const { return mode_ == Mode::kQuiet; }

 private:
  Mode mode_ = Mode::kText;
};

struct SceneJob {
  scenes::Scene scene;
  std::string scene_hash;  // FNV-1a of the scene file's bytes, hex
  pipeline::Cast cast;
  planning::PlannerSettings planner;
};

// The scene file `scene_arg` names: the file itself, or a built-in scene's.
std::filesystem::path scene_file(const std::string& scene_arg);

// `scene_arg` is a scene file, or the name of a built-in scene in
// assets/scenes ("mariachi"); --search-path DIR[:DIR...], --roadmap FILE and
// --time-budget SECONDS (instead of the scene's planning.time_budget) come
// from args.
core::Result<SceneJob> load_scene_job(const std::string& scene_arg, const Args& args,
                                      const Progress& progress);

// The plan as JSON: path, roadmap, stage timings [s] and, when timed, the
// trajectory per frame.
nlohmann::ordered_json plan_json(const SceneJob& job, const planning::PlanOutcome& outcome,
                                 const planning::TimedPath* timed, double trajectory_seconds);

}  // namespace eugene::app
