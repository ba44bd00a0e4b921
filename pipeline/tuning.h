#pragma once
// Tuning (thesis 4.3.3.3, Algorithm 4.1's TuneAnimation): the full body of
// every actor (BodyModel capsules) is checked against the environment, and
// its arms against the rest of it (BodyModel::self_pairs), at every frame; colliding frames are grouped into
// blocks per kinematic chain and each block is solved by the cheapest change that clears it, blended in and
// out over `blend` seconds so the motion stays smooth:
//  - an arm holding the object: another swivel angle (the hand stays on its
//    grasp frame); if none clears, the object pose is re-sampled nearby
//    within the carriers' reach (RLG style) and the arms re-solved;
//  - a free arm: a random collision-free configuration of the chain within
//    its joint limits, warped toward by the smallest amount that clears
//    (bisection);
//  - spine–head: the spine, neck and head bend together, forward, sideways
//    or back, by the smallest angle that clears (bisection);
//  - the legs cannot be tuned: the block is left for failure recovery;
//  - a hand that cannot reach its grasp frame (more than 1 mm off: the
//    planner's reach shell is a model, the animated shoulders sway) gets the
//    object re-sampled nearby, as a grasp chain the arms cannot solve.

#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "pipeline/animate.h"
#include "pipeline/body_model.h"
#include "pipeline/cast.h"
#include "pipeline/residual_checker.h"
#include "planning/reduced_model.h"

namespace eugene::pipeline {

struct TuningSettings {
  double blend = 0.3;                                  // [s] blend-in and blend-out around a block
  int merge_gap = 3;                                   // [frames] blocks closer than this are one
  double swivel_step = core::deg_to_rad(5.0);          // [rad] swivel search step
  double max_swivel_change = core::deg_to_rad(150.0);  // [rad]
  double max_bend = core::deg_to_rad(60.0);            // [rad] spine + neck + head together
  int random_arm_tries = 64;                           // free-arm configurations drawn per block
  int object_tries = 200;                              // object poses drawn per block
  double object_shift = 0.12;                          // [m] largest object displacement tried
  double object_turn = core::deg_to_rad(20.0);         // [rad] largest object yaw change tried
};

struct TuningAction {
  int actor = 0;
  BodyChain chain = BodyChain::kSpineHead;
  int first = 0, last = 0;  // frames of the block (blend frames excluded)
  std::string obstacle;     // what the chain hit first
  // "swivel", "object re-sampling", "random + warp", "spine-head bend", or
  // "unsolved" (the block goes to failure recovery).
  std::string method;
  double amount = 0.0;  // [rad] swivel change or bend; [m] object shift; [1] warp fraction
};

struct TuningReport {
  // Frames where any body part of any actor touches the environment, or an
  // arm enters its own body by more than kSelfContactTolerance.
  int colliding_frames_before = 0;
  int colliding_frames_after = 0;
  std::vector<TuningAction> actions;
  std::vector<int> unsolved_pieces;  // planning::PlannedPath piece indices of unsolved blocks (for recovery)
  bool solved() const { return unsolved_pieces.empty() && colliding_frames_after == 0; }
};

// Tunes the animation in place. Deterministic for a given rng state.
TuningReport tune(Animation& animation, const planning::TimedPath& timed, const Cast& cast,
                  ResidualChecker& checker, core::Rng& rng, const TuningSettings& settings = {});

}  // namespace eugene::pipeline
