#pragma once
// The whole method (thesis Algorithm 4.1; DESIGN §1): plan a path of the
// reduced model, time it, animate it (locomotion, then the arms on the
// object), tune residual collisions; when a block cannot be tuned, forbid
// the roadmap edges of the stretch it lies on and plan again, at most
// planning.max_tries times.

#include <functional>
#include <string>
#include <vector>

#include "core/error.h"
#include "pipeline/animate.h"
#include "pipeline/cast.h"
#include "pipeline/tuning.h"
#include "planning/planner.h"
#include "planning/timing.h"
#include "scenes/scene.h"

namespace eugene::pipeline {

// [s] wall clock per stage, summed over the tries, in the rows of the
// thesis' Tables 4.2–4.6. For reports only.
struct RunSeconds {
  double roadmap_load = 0.0, roadmap_learning = 0.0, path = 0.0, trajectory = 0.0, locomotion = 0.0,
         manipulation = 0.0, residual_collisions = 0.0;
  double total() const {
    return roadmap_load + roadmap_learning + path + trajectory + locomotion + manipulation +
           residual_collisions;
  }
};

struct RunResult {
  bool ok = false;
  std::string failed_stage;  // "plan" or "tune" when !ok
  std::string reason;
  int tries = 0;
  std::vector<std::string> notes;  // one line per try: what happened
  planning::PlanOutcome plan;      // of the last try
  planning::TimedPath timed;
  Animation animation;
  TuningReport tuning;
  RunSeconds seconds;
};

using ProgressFn = std::function<void(const std::string& stage, const std::string& detail)>;

core::Result<RunResult> run(const scenes::Scene& scene, const Cast& cast,
                            const planning::PlannerSettings& planner_settings,
                            const ProgressFn& progress = {}, const TuningSettings& tuning = {});

}  // namespace eugene::pipeline
