#pragma once
// Reeds–Shepp shortest paths (Reeds & Shepp 1990) for a car-like body that
// drives forward and backward with a minimum turning radius: the steering
// method of the mobile manipulator (DESIGN §4 "Steering methods").
//
// A path is at most five segments, each a left arc, a straight line or a right
// arc, with a signed length: positive drives forward, negative in reverse, a
// sign change is a cusp. The shortest path is searched among the 48 words of
// the five families CSC, CCC, CCCC, CCSC and CCSCC; the words of a family are
// obtained from one or two base formulas by the time-flip, reflection and
// backwards symmetries of the problem.

#include <array>
#include <string>
#include <vector>

#include "core/error.h"
#include "planning/pose2.h"

namespace eugene::planning {

enum class SteerType { kLeft, kStraight, kRight };

struct ReedsSheppSegment {
  SteerType type = SteerType::kStraight;
  double length = 0.0;  // [m] along the path; negative in reverse gear
};

struct ReedsSheppPath {
  Pose2 start;                // [m, world], [rad]
  double turning_radius = 1;  // [m]
  std::array<ReedsSheppSegment, 5> segments{};
  int segment_count = 0;

  double length() const;  // [m] sum of the segments' absolute lengths
  // The configuration after driving `s` [m] along the path (clamped to
  // [0, length()]), integrated arc by arc in closed form; heading wrapped to (-pi, pi].
  Pose2 at(double s) const;
  Pose2 end() const;  // at(length())
  // Configurations from start to end (both included) at most `resolution` [m]
  // apart along the path, for collision checking. resolution > 0.
  std::vector<Pose2> sample(double resolution) const;
  std::string word() const;  // e.g. "L+R-S-L-", for reports and tests
};

// The configuration reached from `from` by one segment, in closed form.
Pose2 drive(const Pose2& from, const ReedsSheppSegment& segment, double turning_radius);

// The shortest path from `from` to `to`. One always exists; kBadInput when the
// radius is not positive and finite or a configuration is not finite.
core::Result<ReedsSheppPath> reeds_shepp_shortest(const Pose2& from, const Pose2& to, double turning_radius);

}  // namespace eugene::planning
