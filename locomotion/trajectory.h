#pragma once
// The trajectory one walking actor follows: the planner's output for that
// actor and the locomotion controller's input (DESIGN §1, thesis 4.3.3.1).

#include <string>
#include <vector>

#include "core/geometry.h"

namespace eugene::locomotion {

struct TrajectorySample {
  core::Vec2 position = core::Vec2::Zero();  // [m, world floor] root projected on the floor
  double heading = 0.0;                      // [rad] from +X toward +Y
  double v = 0.0;                            // [m/s] forward speed, >= 0
  double omega = 0.0;                        // [rad/s] heading rate, > 0 turning left
};

struct Trajectory {
  double fps = 30.0;  // [frames/s]; sample i is at time i / fps
  std::vector<TrajectorySample> samples;

  int frame_count() const { return static_cast<int>(samples.size()); }
  double duration() const { return samples.size() < 2 ? 0.0 : (frame_count() - 1) / fps; }
};

// Empty when usable; otherwise the reason naming the first bad frame: a
// non-finite value, a negative speed, or a jump between consecutive frames
// larger than max_speed [m/s] / max_turn_rate [rad/s] allow at this frame rate.
std::string validate(const Trajectory& trajectory, double max_speed = 3.0, double max_turn_rate = 6.0);

}  // namespace eugene::locomotion
