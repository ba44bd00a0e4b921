#pragma once
// How the carried object is held relative to each carrier over the finished
// animation (issue 13: "carried object within its rest pose"): its pose in
// the carrier's base frame (origin on the floor under the carrier, +X its
// heading, Z up) against the one it has at the start, the rest hold.

#include <array>
#include <vector>

#include "pipeline/animation.h"
#include "planning/timing.h"
#include "scenes/scene.h"

namespace eugene::pipeline {

inline constexpr double kRestHoldShift = 0.10;    // [m] horizontally or vertically, within the rest hold
inline constexpr double kRestHoldTurnDeg = 10.0;  // [deg] of yaw, within the rest hold

struct ObjectHold {
  int frames_off_rest = 0;                        // frames beyond kRestHoldShift or kRestHoldTurnDeg
  std::vector<std::array<int, 2>> runs_off_rest;  // [first, last] frames of each such run
  double max_shift_m = 0.0;                       // [m] horizontal
  double max_rise_m = 0.0;                        // [m] above the rest height
  double max_drop_m = 0.0;                        // [m] below it
  double max_turn_deg = 0.0;
};

// Actor `actor`'s hold of the object over the animation; its base per frame
// from the timed path, its rest hold from the scene's start poses.
ObjectHold object_hold(const Animation& animation, const planning::TimedPath& timed,
                       const scenes::Scene& scene, int actor);

}  // namespace eugene::pipeline
