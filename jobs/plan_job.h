#pragma once
// The planning stage alone on a loaded scene job: the roadmap (learnt, or
// loaded and extended, and saved when the job names a file), the path, its
// trajectory; plan.json and optionally a top view of roadmap and path.

#include <filesystem>
#include <optional>

#include "core/error.h"
#include "core/stage.h"
#include "jobs/scene_job.h"
#include "planning/planner.h"
#include "planning/timing.h"

namespace eugene::jobs {

struct PlanFiles {
  std::filesystem::path plan_json;
  std::optional<std::filesystem::path> top_png;
};

struct PlanResult {
  planning::PlanOutcome outcome;
  std::optional<planning::TimedPath> timed;  // when a path was found
};

// No path is a result (outcome.found false, plan.json says why); errors are
// unusable settings and files that cannot be written.
core::Result<PlanResult> run_plan_job(const SceneJob& job, const PlanFiles& files,
                                      core::StageContext& context);

}  // namespace eugene::jobs
