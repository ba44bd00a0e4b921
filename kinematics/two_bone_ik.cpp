#include "kinematics/two_bone_ik.h"

#include <algorithm>
#include <cmath>

namespace eugene::kinematics {
namespace {

using core::Quat;
using core::Vec3;

constexpr double kTiny = 1e-12;

// Any unit vector perpendicular to `axis` (unit).
core::Vec3 any_perpendicular(const core::Vec3& axis) {
  const core::Vec3 helper = std::abs(axis.x()) < 0.9 ? core::Vec3::UnitX() : core::Vec3::UnitY();
  return axis.cross(helper).normalized();
}

// The component of v perpendicular to the unit axis, normalised; `fallback`
// when v is (nearly) along the axis.
core::Vec3 perpendicular_direction(const core::Vec3& v, const core::Vec3& axis, const core::Vec3& fallback) {
  const core::Vec3 perp = v - v.dot(axis) * axis;
  const double length = perp.norm();
  return length > 1e-9 * std::max(1.0, v.norm()) ? core::Vec3(perp / length) : fallback;
}

}  // namespace

TwoBoneIkSolution solve_two_bone_ik(const core::Vec3& root, const core::Vec3& mid, const core::Vec3& end,
                                    const core::Vec3& target, const core::Vec3& pole) {
  TwoBoneIkSolution solution;
  solution.mid = mid;
  solution.end = end;
  const core::Vec3 upper = mid - root;
  const core::Vec3 lower = end - mid;
  const double l1 = upper.norm();
  const double l2 = lower.norm();
  if (l1 < kTiny || l2 < kTiny) {
    solution.clamped = true;
    return solution;
  }

  // Direction to the target; a target on the root keeps the current direction.
  const core::Vec3 to_target = target - root;
  const double distance = to_target.norm();
  const core::Vec3 current_dir =
      (end - root).norm() > kTiny ? core::Vec3((end - root).normalized()) : core::Vec3(upper / l1);
  const core::Vec3 dir = distance > kTiny ? core::Vec3(to_target / distance) : current_dir;
  const double min_reach = std::abs(l1 - l2);
  const double max_reach = l1 + l2;
  const double reach = std::clamp(distance, min_reach, max_reach);
  solution.clamped = distance > max_reach || distance < min_reach;

  // 1. Knee: set the interior angle so the chain spans `reach`, rotating the
  // lower bone about the knee's hinge. The hinge is the bones' own, its sign
  // taken from the pole (so a knee passing through straight keeps bending the
  // same way) and the pole's alone when the leg is straight.
  const core::Vec3 to_root = -upper;
  const core::Vec3 fallback_bend =
      perpendicular_direction(upper, current_dir, any_perpendicular(current_dir));
  const core::Vec3 pole_hinge =
      current_dir.cross(perpendicular_direction(pole - root, current_dir, fallback_bend));
  core::Vec3 hinge = to_root.cross(lower);
  if (hinge.norm() < 1e-6 * l1 * l2) hinge = pole_hinge;
  hinge.normalize();
  if (hinge.dot(pole_hinge) < 0.0) hinge = -hinge;
  const double current_angle = std::atan2(to_root.cross(lower).dot(hinge), to_root.dot(lower));
  const double cos_wanted = std::clamp((l1 * l1 + l2 * l2 - reach * reach) / (2.0 * l1 * l2), -1.0, 1.0);
  const core::Quat knee(Eigen::AngleAxisd(std::acos(cos_wanted) - current_angle, hinge));
  const core::Vec3 bent_end = mid + knee * lower;

  // 2. Swing the whole chain about the root so the end points at the target.
  const core::Quat swing = core::Quat::FromTwoVectors(bent_end - root, dir);

  // 3. Twist about root→target so the knee lies in the pole plane, pole side:
  // turn the swung hinge onto the pole plane's normal. The hinge stays
  // defined for a straight leg, where the knee's side of the line does not.
  const core::Vec3 bend = perpendicular_direction(
      pole - root, dir, perpendicular_direction(swing * upper, dir, any_perpendicular(dir)));
  const core::Vec3 wanted_hinge = dir.cross(bend);
  const core::Vec3 swung_hinge = perpendicular_direction(swing * hinge, dir, wanted_hinge);
  const double twist_angle =
      std::atan2(dir.dot(swung_hinge.cross(wanted_hinge)), swung_hinge.dot(wanted_hinge));
  const core::Quat twist(Eigen::AngleAxisd(twist_angle, dir));

  solution.upper = (twist * swing).normalized();
  solution.lower = (solution.upper * knee).normalized();
  solution.mid = root + solution.upper * upper;
  solution.end = solution.mid + solution.lower * lower;
  return solution;
}

}  // namespace eugene::kinematics
