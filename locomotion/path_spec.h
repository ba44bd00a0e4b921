#pragma once
// Path specifications: a small text file of primitive segments, so that the
// locomotion controller can be driven without the planner
// (`eugene locomotion --path SPEC`). One command per line, `#` comments:
//
//   start X Y HEADING       initial pose [m, m, deg]; default 0 0 0
//   speed V                 cruise speed [m/s] for the segments that follow
//   accel A                 acceleration limit [m/s^2]; default 0.8
//   from_rest               start standing and accelerate (else start at speed)
//   to_rest                 decelerate and stop at the end (else end at speed)
//   straight LENGTH         [m]
//   arc RADIUS ANGLE        [m, deg]; positive ANGLE turns left
//   scurve LENGTH OFFSET    [m, m]; a smooth lateral shift, positive to the left
//   waypoint X Y            [m] straight to the point, corners rounded with
//   corner RADIUS           [m] the radius used at waypoint corners; default 1
//   hold SECONDS            stand still [s] (at the start or the end)
//
// The path is timed under the speed and acceleration limits and sampled at a
// frame rate into a Trajectory.

#include <filesystem>
#include <string>
#include <string_view>

#include "core/error.h"
#include "locomotion/trajectory.h"

namespace eugene::locomotion {

core::Result<Trajectory> parse_path_spec(std::string_view text, const std::string& display_name, double fps);
core::Result<Trajectory> read_path_spec(const std::filesystem::path& path, double fps);

}  // namespace eugene::locomotion
