#pragma once
// The cast of a scene: one Actor per scene actor (pipeline/actor.h), built
// once before the first stage, and the settings of the stages that follow
// from the whole cast.

#include <memory>
#include <vector>

#include "core/error.h"
#include "pipeline/actor.h"
#include "planning/planner.h"
#include "planning/reduced_model.h"
#include "planning/timing.h"
#include "scenes/scene.h"

namespace eugene::pipeline {

struct Cast {
  std::vector<std::unique_ptr<Actor>> actors;  // scene order
  const Actor& actor(int index) const { return *actors[index]; }
};

// Every actor of the scene, motion libraries read once per folder. Fails
// with the first actor's error (a library's names its file and line).
core::Result<Cast> load_cast(const scenes::Scene& scene,
                             const locomotion::MotionLibrarySettings& settings = {});

// The run's one reduced model of the scene, with the cast's reach; kBadInput
// with the scene file and the object's line when a carrier cannot hold the
// object where it starts or must end (the task is unusable as written).
core::Result<std::shared_ptr<const planning::ReducedModel>> reduced_model(const scenes::Scene& scene,
                                                                          const Cast& cast);

// Planner settings for the cast: the smallest curvature bound over the
// actors, each actor's steering, the scene's resolution.
planning::PlannerSettings planner_settings(const scenes::Scene& scene, const Cast& cast);
// [s] every shot ends with the cast standing this long at the goal: walkers
// come to rest on both feet (a stop's settling steps) before the last frame.
inline constexpr double kEndHold = 1.0;

// Timing settings at the scene's frame rate within every actor's hull, the
// goal held kEndHold.
planning::TimingSettings timing_settings(const scenes::Scene& scene, const Cast& cast);
std::vector<planning::ReachModel> reach_models(const Cast& cast);

}  // namespace eugene::pipeline
