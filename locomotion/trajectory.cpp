#include "locomotion/trajectory.h"

#include <cmath>
#include <sstream>

namespace eugene::locomotion {

std::string validate(const Trajectory& trajectory, double max_speed, double max_turn_rate) {
  if (!(trajectory.fps > 0.0) || !std::isfinite(trajectory.fps))
    return "frame rate must be positive and finite";
  if (trajectory.samples.empty()) return "trajectory has no samples";
  const double dt = 1.0 / trajectory.fps;
  // A step may exceed the speed limit a little: positions are rounded and the
  // speed is a sampled value, not the chord; 1.5x still catches teleports.
  const double max_step = 1.5 * max_speed * dt + 1e-9;
  const double max_turn = 1.5 * max_turn_rate * dt + 1e-9;
  for (int f = 0; f < trajectory.frame_count(); ++f) {
    const TrajectorySample& s = trajectory.samples[f];
    std::ostringstream reason;
    reason << "frame " << f << ": ";
    if (!s.position.allFinite() || !std::isfinite(s.heading) || !std::isfinite(s.v) ||
        !std::isfinite(s.omega)) {
      reason << "non-finite value";
      return reason.str();
    }
    if (s.v < 0.0) {
      reason << "negative speed " << s.v << " m/s (walking is forward only)";
      return reason.str();
    }
    if (s.v > max_speed || std::abs(s.omega) > max_turn_rate) {
      reason << "speed " << s.v << " m/s or turn rate " << s.omega << " rad/s beyond the limits " << max_speed
             << " m/s, " << max_turn_rate << " rad/s";
      return reason.str();
    }
    if (f == 0) continue;
    const TrajectorySample& p = trajectory.samples[f - 1];
    const double step = (s.position - p.position).norm();
    const double turn = std::abs(core::wrap_angle(s.heading - p.heading));
    if (step > max_step) {
      reason << "jump of " << step << " m from the previous frame (at most " << max_step << " m at "
             << trajectory.fps << " frames/s)";
      return reason.str();
    }
    if (turn > max_turn) {
      reason << "heading jump of " << turn << " rad from the previous frame (at most " << max_turn << " rad)";
      return reason.str();
    }
  }
  return {};
}

}  // namespace eugene::locomotion
