#pragma once
// The actor seam: a member of the cast is one kind of actor — today a
// `human` (pipeline/human.h); mobile manipulators, manipulators and
// humanoids later — and this is all the stages know of it: what it brings to
// planning (its part of the reduced model, its steering, its reach), to
// animation (its motion along a trajectory), to grasping (its arms), to
// tuning (its body) and to reports and export. A new kind is a new file
// implementing Actor and one case in make_actor().

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "kinematics/arm_skeleton.h"
#include "locomotion/motion_library.h"
#include "locomotion/naturalness.h"
#include "locomotion/trajectory.h"
#include "locomotion/velocity_hull.h"
#include "mocap/roles.h"
#include "pipeline/animation.h"
#include "pipeline/body_model.h"
#include "planning/actor_curve.h"
#include "planning/reach.h"
#include "scenes/scene.h"

namespace eugene::pipeline {

// What an actor brings to the reduced model and the planner.
struct ActorPlanning {
  planning::ReachModel reach;  // where its hands reach [m, base frame]
  planning::Steering steering = planning::Steering::kForwardBezier;
  double curvature_bound = 0.0;  // [1/m] the sharpest turn it may be planned
  // The (v, ω) its animation covers [m/s, rad/s], for the timing's figures.
  std::optional<locomotion::VelocityHull> hull;
};

// DESIGN §5 figures of one actor's animation; a kind without feet has no
// foot figures. The report writes those that are there.
struct ActorFigures {
  struct Feet {
    locomotion::FootSkate skate;         // on the joints foot locking pinned
    locomotion::FootSkate design_skate;  // on the DESIGN §5 contacts before locking
    double contact_height_error = 0.0;   // [m]
    // The walk as an animator sees it (locomotion/naturalness.h): knee and
    // pelvis while walking, against the library's own cycles at the walk's
    // median speed; feet sliding at floor height; the standing frames.
    locomotion::GaitShape gait, source_gait;
    locomotion::FloorSlide floor_slide;
    locomotion::RestPoses rest;
  };
  std::optional<Feet> feet;
  locomotion::PathError path;
  locomotion::Continuity continuity;
  SelfContact self_contact;  // the body model's arms against the rest of it
  int outside_hull_frames = 0;
  int uncovered_hull_frames = 0;  // of those, beyond the start and stop ramps (LocomotionReport)
};

class Actor {
 public:
  virtual ~Actor() = default;

  virtual const ActorPlanning& planning() const = 0;
  // Its motion along its trajectory [m, world, Z up], before the hands go
  // on the object (ActorAnimation::hands empty).
  virtual core::Result<ActorAnimation> animate(const locomotion::Trajectory& trajectory) const = 0;
  // The arm of a hand, for grasping; nullptr when it has none that holds.
  virtual const kinematics::SkeletonArm* arm(scenes::Hand hand) const = 0;
  // Its body as capsules, for tuning.
  virtual const BodyModel& body() const = 0;
  // Its skeleton's joint roles, on which the exported body is fitted.
  virtual const mocap::JointRoles& roles() const = 0;
  virtual ActorFigures figures(const ActorAnimation& animation,
                               const locomotion::Trajectory& trajectory) const = 0;
};

// Motion libraries read once per folder for a whole cast.
using LibraryCache = std::vector<std::pair<std::string, std::shared_ptr<const locomotion::MotionLibrary>>>;

// The one place an actor's kind is turned into its implementation.
core::Result<std::unique_ptr<Actor>> make_actor(const scenes::Actor& actor, double fps,
                                                LibraryCache& libraries,
                                                const locomotion::MotionLibrarySettings& settings);

}  // namespace eugene::pipeline
