#pragma once
// The animation stage (thesis 4.3.2, Algorithm 4.1's GenerateAnimation): each
// actor's locomotion follows its trajectory, then its hands are put on their
// grasp frames by the arm IK at every frame. The object follows the timed
// path exactly.

#include <array>
#include <vector>

#include "core/error.h"
#include "core/stage.h"
#include "pipeline/animation.h"
#include "pipeline/cast.h"
#include "planning/timing.h"
#include "scenes/scene.h"

namespace eugene::pipeline {

// The palm frame [world] of a grasp at an object pose [object → world].
inline core::Transform palm_world(const core::Transform& object_pose, const scenes::Grasp& grasp) {
  return object_pose * grasp.frame;
}

// Stage timings go to the context's rows "locomotion" and "manipulation".
core::Result<Animation> animate(const planning::TimedPath& timed, const scenes::Scene& scene,
                                const Cast& cast, core::StageContext& context);

// Re-solves actor a's holding arms at frame f for the frame's current spine
// (after tuning moved it), keeping each arm's swivel as close as possible;
// with `arms_out_of_body`, an arm that would pass through the body's
// capsules turns its elbow out to the nearest swivel that clears them (a
// search of up to 240 IK solves: the manipulation stage's first pass, not
// tuning's many trials, which check the body themselves).
void resolve_grasps(Animation& animation, const Cast& cast, int actor, int frame,
                    bool arms_out_of_body = false);

// Re-solves the runs of frames within [first, last] on which `hand` of actor
// a found no swivel within its joint limits, with the swivel going linearly
// from the value on the frame before the run to the one after it (runs are
// cut at first and last; frames outside are not changed).
void bridge_infeasible_runs(Animation& animation, const Cast& cast, int actor, HandTrack& hand, int first,
                            int last);

}  // namespace eugene::pipeline
