#pragma once
// A configuration of a floor-bound body (walking actor's cylinder, car-like
// robot's box): position on the floor and heading (DESIGN §3, §4 "Reduced model").

namespace eugene::planning {

struct Pose2 {
  double x = 0.0;      // [m, world]
  double y = 0.0;      // [m, world]
  double theta = 0.0;  // [rad] heading, from +X toward +Y
};

}  // namespace eugene::planning
