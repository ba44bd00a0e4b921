#pragma once
// An animation as the stages make it: per actor its clip and its hands on
// the object, and the object's track. What animate writes, tuning changes and
// the exporters read.

#include <array>
#include <optional>
#include <vector>

#include "core/geometry.h"
#include "locomotion/locomotion.h"
#include "mocap/skeleton.h"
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
  mocap::Clip clip;  // its skeleton, metres, world Z up
  // A walker's locomotion before manipulation (contacts, report); empty for
  // kinds that do not walk from a motion library.
  std::optional<locomotion::LocomotionResult> locomotion;
  std::array<HandTrack, 2> hands;  // [0] left, [1] right
  double max_grasp_error() const;  // [m] over both hands and all frames
};

struct Animation {
  double fps = 30.0;
  std::vector<ActorAnimation> actors;   // scene order
  std::vector<core::Transform> object;  // object → world per frame [m]
  int frame_count() const { return static_cast<int>(object.size()); }
};

}  // namespace eugene::pipeline
