#include "locomotion/foot_geometry.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace eugene::locomotion::foot_geometry {

core::Vec3 pelvis_forward(const WorldPose& world, const mocap::JointRoles& roles) {
  const core::Vec3 across = world.positions[roles.left_leg.hip] - world.positions[roles.right_leg.hip];
  return across.cross(core::Vec3::UnitZ()).normalized();
}

double lowering_to_reach(const core::Vec3& hip, const core::Vec3& target, double radius) {
  const double across2 = (target - hip).head<2>().squaredNorm();
  if (across2 >= radius * radius) return 0.0;
  return std::max(0.0, hip.z() - target.z() - std::sqrt(radius * radius - across2));
}

std::optional<core::Vec3> point_within_reach(const core::Vec3& hip, double radius, const core::Vec3& toe,
                                             double foot_length, const core::Vec3& preferred) {
  const core::Vec3 axis = hip - toe;
  const double d = axis.norm();
  if (d < 1e-9 || d > radius + foot_length || d < std::abs(radius - foot_length)) return std::nullopt;
  const core::Vec3 u = axis / d;
  const double a = (d * d + foot_length * foot_length - radius * radius) / (2.0 * d);
  const core::Vec3 centre = toe + a * u;
  const double circle = std::sqrt(std::max(0.0, foot_length * foot_length - a * a));
  core::Vec3 off = preferred - centre;
  off -= off.dot(u) * u;
  if (off.squaredNorm() < 1e-18) return std::nullopt;
  return centre + circle * off.normalized();
}

void close_gaps(std::vector<unsigned char>& heel, std::vector<unsigned char>& toe, int max_gap) {
  const int frames = static_cast<int>(heel.size());
  for (int f = 1; f < frames;) {
    if (heel[f] || toe[f]) {
      ++f;
      continue;
    }
    int end = f;
    while (end < frames && !heel[end] && !toe[end]) ++end;
    if (end < frames && end - f <= max_gap) {
      for (int g = f; g < end; ++g) {
        heel[g] = heel[f - 1];
        toe[g] = toe[f - 1];
      }
    }
    f = end;
  }
}

FootTarget rolled_toward(const core::Vec3& before, const core::Vec3& toe, double max_step,
                         const core::Vec3& hip, double max_reach, FootTarget target) {
  if ((target.ankle - before).head<2>().norm() <= max_step) return target;
  const core::Vec3 from = before - toe;
  const core::Quat full = core::Quat::FromTwoVectors(from, target.ankle - toe);
  const auto turned = [&](double fraction) -> core::Vec3 {
    return toe + core::Quat::Identity().slerp(fraction, full) * from;
  };
  const auto bisect = [](double low, double high, const auto& past) {
    for (int i = 0; i < 30; ++i) {
      const double middle = 0.5 * (low + high);
      (past(middle) ? high : low) = middle;
    }
    return std::pair{low, high};
  };
  double fraction =
      bisect(0.0, 1.0, [&](double x) { return (turned(x) - before).head<2>().norm() > max_step; }).first;
  if ((turned(fraction) - hip).norm() > max_reach) {
    fraction = bisect(fraction, 1.0, [&](double x) { return (turned(x) - hip).norm() <= max_reach; }).second;
  }
  const core::Vec3 ankle = turned(fraction);
  target.turn = core::Quat::FromTwoVectors(toe - target.ankle, toe - ankle) * target.turn;
  target.ankle = ankle;
  return target;
}

}  // namespace eugene::locomotion::foot_geometry
