#pragma once
// The geometry the closed-form robot-arm solvers (six_r_ik.h, seven_r_ik.h)
// share: joints as rotations about lines (a product of exponentials),
// Paden–Kahan subproblem 1, and joint angles taken modulo 2π into limits.

#include <optional>
#include <span>
#include <string>

#include "core/geometry.h"

namespace eugene::kinematics::screw {

inline constexpr double kAxisTolerance = 1e-6;  // [rad] parallel / perpendicular
inline constexpr double kMeetTolerance = 1e-6;  // [m] axes meeting
// acos arguments and discriminants this far beyond their range are rounding
// at the edge of the workspace, not an unreachable pose.
inline constexpr double kEdge = 1e-10;

// Why a solver cannot take these joints ("joint 3 axis is not a unit
// vector", "joint 2 lower limit above upper"), empty when it can.
std::string joints_problem(std::span<const core::Vec3> axes, std::span<const double> lower,
                           std::span<const double> upper);

// The rigid motion turning `angle` [rad] about the line through `point` along
// unit `axis` [m, base frame].
core::Transform rotation_about(const core::Vec3& point, const core::Vec3& axis, double angle);

// The product of exponentials of the first angles.size() joints, base
// first: where they move a point or frame placed at the zero configuration
// [m, base frame].
core::Transform joints_motion(std::span<const core::Vec3> points, std::span<const core::Vec3> axes,
                              std::span<const double> angles);

// Subproblem 1: the angle that turns x onto y about unit axis u, both taken
// in the plane normal to u; nullopt when x or y lies along u (any angle does).
std::optional<double> turn_about(const core::Vec3& u, const core::Vec3& x, const core::Vec3& y);

// acos of a value that may be a rounding beyond ±1; nullopt when truly beyond.
std::optional<double> safe_acos(double value);

// θ + 2πk within [lower, upper] nearest `reference` [rad]; nullopt when none is.
std::optional<double> within(double theta, double reference, double lower, double upper);

}  // namespace eugene::kinematics::screw
