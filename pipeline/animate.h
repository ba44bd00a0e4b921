#pragma once
// The animation stage (thesis 4.3.2, Algorithm 4.1's GenerateAnimation): each
// actor's locomotion follows its trajectory, then its hands are put on their
// grasp frames by the arm IK at every frame. The object follows the timed
// path exactly.

#include <array>
#include <vector>

#include "core/error.h"
#include "locomotion/locomotion.h"
#include "pipeline/cast.h"
#include "planning/timing.h"
#include "scenes/scene.h"

namespace eugene::pipeline {

struct HandTrack {
  bool holds = false;          // the actor holds the object with this hand
  scenes::Grasp grasp;         // when it does
  std::vector<double> swivel;  // [rad] per frame
  std::vector<double> error;   // [m] palm position error per frame
  // Per frame, 1 where no swivel keeps the arm within its joint limits: the
  // swivel there is interpolated across the run, limits slightly exceeded.
  std::vector<unsigned char> beyond_limits;
  int frames_beyond_limits() const;
};

struct ActorAnimation {
  mocap::Clip clip;                         // the library skeleton, metres, world Z up
  locomotion::LocomotionResult locomotion;  // before manipulation (contacts, report)
  std::array<HandTrack, 2> hands;           // [0] left, [1] right
  double max_grasp_error() const;           // [m] over both hands and all frames
};

struct Animation {
  double fps = 30.0;
  std::vector<ActorAnimation> actors;   // scene order
  std::vector<core::Transform> object;  // object → world per frame [m]
  int frame_count() const { return static_cast<int>(object.size()); }
};

struct StageSeconds {  // [s] wall clock, for reports only
  double locomotion = 0.0, manipulation = 0.0;
};

core::Result<Animation> animate(const planning::TimedPath& timed, const scenes::Scene& scene,
                                const Cast& cast, StageSeconds* seconds = nullptr);

// Re-solves actor a's holding arms at frame f for the frame's current spine
// (after tuning moved it), keeping each arm's swivel as close as possible.
void resolve_grasps(Animation& animation, const Cast& cast, int actor, int frame);

// Re-solves the runs of frames within [first, last] on which `hand` of actor
// a found no swivel within its joint limits, with the swivel going linearly
// from the value on the frame before the run to the one after it (runs are
// cut at first and last; frames outside are not changed).
void bridge_infeasible_runs(Animation& animation, const Cast& cast, int actor, HandTrack& hand, int first,
                            int last);

}  // namespace eugene::pipeline
