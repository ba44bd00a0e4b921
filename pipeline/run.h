#pragma once
// The whole method (thesis Algorithm 4.1; DESIGN §1): plan a path of the
// reduced model, time it, animate it (locomotion, then the arms on the
// object), tune residual collisions; when a block cannot be tuned, forbid
// the roadmap edges of the stretch it lies on and plan again, at most
// planning.max_tries times.

#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/stage.h"
#include "pipeline/animate.h"
#include "pipeline/cast.h"
#include "pipeline/tuning.h"
#include "planning/planner.h"
#include "planning/timing.h"
#include "scenes/scene.h"

namespace eugene::pipeline {

struct RunResult {
  bool ok = false;
  std::string failed_stage;  // "plan" or "tune" when !ok
  std::string reason;
  int tries = 0;
  std::vector<std::string> notes;  // one line per try: what happened
  // What a user should know of the last try's animation though it succeeded,
  // one line each naming the actor.
  std::vector<std::string> warnings;
  planning::PlanOutcome plan;  // of the last try
  planning::TimedPath timed;
  Animation animation;
  TuningReport tuning;
};

// On the run's one reduced model of the scene (pipeline/cast.h). Progress and
// the seconds of every stage, summed over the tries, go to the context, in
// the rows of the thesis' Tables 4.2–4.6: "roadmap_load", "roadmap_learning",
// "path", "trajectory", "locomotion", "manipulation", "residual_collisions".
core::Result<RunResult> run(const scenes::Scene& scene, const Cast& cast,
                            std::shared_ptr<const planning::ReducedModel> model,
                            const planning::PlannerSettings& planner_settings, core::StageContext& context,
                            const TuningSettings& tuning = {});

}  // namespace eugene::pipeline
