#include "kinematics/screw_geometry.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace eugene::kinematics::screw {

std::string joints_problem(std::span<const core::Vec3> axes, std::span<const double> lower,
                           std::span<const double> upper) {
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const std::string joint = "joint " + std::to_string(i + 1);
    if (std::abs(axes[i].norm() - 1.0) > 1e-9) return joint + " axis is not a unit vector";
    if (!(lower[i] <= upper[i])) return joint + " lower limit above upper";
  }
  return {};
}

core::Transform rotation_about(const core::Vec3& point, const core::Vec3& axis, double angle) {
  core::Transform g = core::Transform::Identity();
  g.linear() = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  g.translation() = point - g.linear() * point;
  return g;
}

core::Transform joints_motion(std::span<const core::Vec3> points, std::span<const core::Vec3> axes,
                              std::span<const double> angles) {
  core::Transform motion = core::Transform::Identity();
  for (std::size_t i = 0; i < angles.size(); ++i)
    motion = motion * rotation_about(points[i], axes[i], angles[i]);
  return motion;
}

std::optional<double> turn_about(const core::Vec3& u, const core::Vec3& x, const core::Vec3& y) {
  const core::Vec3 xp = x - u * u.dot(x), yp = y - u * u.dot(y);
  if (xp.norm() < 1e-9 || yp.norm() < 1e-9) return std::nullopt;
  return std::atan2(u.dot(xp.cross(yp)), xp.dot(yp));
}

std::optional<double> safe_acos(double value) {
  if (!(std::abs(value) <= 1.0 + kEdge)) return std::nullopt;  // NaN too
  return std::acos(std::clamp(value, -1.0, 1.0));
}

std::optional<double> within(double theta, double reference, double lower, double upper) {
  if (!std::isfinite(theta)) return std::nullopt;
  const double turn = 2.0 * core::kPi;
  // θ + 2πk for the k nearest the reference's among those inside the limits.
  double k = std::round((reference - theta) / turn);
  if (std::isfinite(lower)) k = std::max(k, std::ceil((lower - 1e-12 - theta) / turn));
  if (std::isfinite(upper)) k = std::min(k, std::floor((upper + 1e-12 - theta) / turn));
  const double candidate = theta + turn * k;
  if (candidate < lower - 1e-12 || candidate > upper + 1e-12) return std::nullopt;
  return candidate;
}

}  // namespace eugene::kinematics::screw
