#pragma once
// Time parameterization of a planned path (thesis 4.3.3.1, DESIGN §4
// "Trajectory"): the geometric path becomes one trajectory per actor at the
// scene's frame rate, all on one clock, so that every frame is a configuration
// of the path and the object stays where its carriers can reach it.
//
// The path is driven by one parameter σ [m] that grows by each local path's
// extent (the farthest any entity moves on it); on a local path actor i covers
// r_i = L_i / extent metres per metre of σ. The speed profile σ̇ is the
// fastest one within every actor's limits (ActorLimits and the locomotion
// controller's (v, ω) hull at the curve's curvature), found by the classic
// backward–forward pass on σ̇² with bounded σ̈, starting and ending at rest.
// Where a local path meets the next one an actor's ratio r_i changes, so its
// speed would jump; σ̇ there is limited so that the jump stays within one
// frame's worth of that actor's acceleration limit.

#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "locomotion/trajectory.h"
#include "locomotion/velocity_hull.h"
#include "planning/planner.h"
#include "scenes/scene.h"

namespace eugene::planning {

struct TimingSettings {
  double fps = 30.0;   // [frames/s] of the result
  double step = 0.01;  // [m of σ] discretization of the speed profile
  // [s] a jump of curvature or of an actor's speed ratio where two local paths
  // meet may change (v, ω) by what the accelerations allow in this time: the
  // locomotion controller blends its cycles over about as long. Smaller values
  // slow the actors down at every junction.
  double junction_blend = 0.2;
  // [s] the goal held still after the motion ends: walkers come to rest and
  // stand (a stop's settling steps need this time), and the shot has a tail.
  double end_hold = 0.0;
  // Per actor (scene order): the locomotion controller's feasible (v, ω)
  // region; actors without one are held to their ActorLimits only.
  std::vector<std::optional<locomotion::VelocityHull>> hulls;
  std::string validate() const;  // empty when usable
};

// Largest figures of one actor's trajectory, measured on its frames by
// finite differences (what a reader of the frames sees). Accelerations are
// taken between frames of one local path; a change of local path between two
// frames counts as a junction, whose jumps are listed apart (each at most
// the limit's acceleration × junction_blend, plus the discretization).
struct ActorMotionFigures {
  double max_speed = 0.0;              // [m/s]
  double max_turn_rate = 0.0;          // [rad/s]
  double max_acceleration = 0.0;       // [m/s^2]
  double max_turn_acceleration = 0.0;  // [rad/s^2]
  double max_speed_jump = 0.0;         // [m/s] between two frames across a junction
  double max_turn_rate_jump = 0.0;     // [rad/s] between two frames across a junction
  int outside_hull_frames = 0;         // (v, ω) outside the actor's hull (slow start and stop included)
};

struct TimedPath {
  double fps = 30.0;
  std::vector<Configuration> frames;           // frame n at time n / fps; first = start, last = goal
                                               // (the goal from the end of the motion on, when held)
  std::vector<locomotion::Trajectory> actors;  // per actor, the same frames
  std::vector<ActorMotionFigures> figures;     // per actor
  // Per frame, the index into PlannedPath::pieces of the local path it lies
  // on (failure recovery maps a frame back to a roadmap edge with it).
  std::vector<int> piece;
  double duration() const { return frames.size() < 2 ? 0.0 : (frames.size() - 1) / fps; }  // [s]
};

// The most frames a trajectory may have (20 minutes at 30 fps): a bound on
// the memory and time of every later stage, whatever the limits and the path.
inline constexpr int kMaxTrajectoryFrames = 36'000;

// kBadInput when the settings or a limit are unusable, the path is empty, or
// the motion would take more than kMaxTrajectoryFrames (naming the scene file
// and the slowest actor's line).
core::Result<TimedPath> time_path(const PlannedPath& path, const scenes::Scene& scene,
                                  const TimingSettings& settings);

}  // namespace eugene::planning
