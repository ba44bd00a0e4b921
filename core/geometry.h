#pragma once
// Eigen vocabulary types. World frame: right-handed, Z up, floor at z = 0,
// headings measured from +X toward +Y (DESIGN §3). SI units throughout.

#include <Eigen/Geometry>

namespace eugene::core {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;
using Mat3 = Eigen::Matrix3d;
using Transform = Eigen::Isometry3d;

inline constexpr double kPi = 3.14159265358979323846;

inline double deg_to_rad(double deg) { return deg * kPi / 180.0; }
inline double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

// Wraps an angle [rad] to (-pi, pi].
double wrap_angle(double angle);

// Rotation angle [rad, 0..pi] between two unit quaternions, sign-insensitive.
double rotation_angle_between(const Quat& a, const Quat& b);

// 3x² − 2x³ of x clamped to [0, 1]: 0 to 1 with zero slope at both ends,
// the ease of every blend in and out.
double smoothstep(double x);

}  // namespace eugene::core
