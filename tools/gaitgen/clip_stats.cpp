#include "tools/gaitgen/clip_stats.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace eugene::gaitgen {

using mocap::Vec3;

namespace {

double horizontal(const Vec3& a, const Vec3& b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

// Least-squares slope of y over x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

WalkStats measure_walk(const mocap::Clip& clip, const MannequinDims& dims) {
  const mocap::Skeleton& s = clip.skeleton;
  const int n = clip.frame_count();
  const double dt = 1.0 / clip.fps;
  const int hip_l = s.find("hip_l"), hip_r = s.find("hip_r");
  const std::array<int, 2> ankle{s.find("ankle_l"), s.find("ankle_r")};
  const std::array<int, 2> toe{s.find("toe_l"), s.find("toe_r")};

  std::vector<std::vector<mocap::Transform>> world(static_cast<std::size_t>(n));
  std::vector<double> time(n), heading(n);
  for (int f = 0; f < n; ++f) {
    world[f] = mocap::forward_kinematics(s, clip.frames[f]);
    time[f] = f * dt;
    const Vec3 across = world[f][hip_r].translation() - world[f][hip_l].translation();
    const Vec3 forward = Vec3::UnitZ().cross(across);
    heading[f] = std::atan2(forward.y(), forward.x());
    if (f > 0) heading[f] = heading[f - 1] + core::wrap_angle(heading[f] - heading[f - 1]);
  }
  WalkStats stats;
  stats.turn_rate = slope(time, heading);
  const double heading0 = heading[0] - stats.turn_rate * 0.0;
  double distance = 0.0;
  double lateral_min = std::numeric_limits<double>::max(), lateral_max = -lateral_min;
  stats.root_height_min = lateral_min;
  stats.root_height_max = lateral_max;
  double mean_heading_offset = 0.0;
  for (int f = 0; f < n; ++f) mean_heading_offset += (heading[f] - stats.turn_rate * time[f] - heading0) / n;
  for (int f = 0; f < n; ++f) {
    const Vec3 root = world[f][0].translation();
    stats.root_height_min = std::min(stats.root_height_min, root.z());
    stats.root_height_max = std::max(stats.root_height_max, root.z());
    const double h = heading0 + mean_heading_offset + stats.turn_rate * time[f];
    if (f > 0) {
      const Vec3 step = root - world[f - 1][0].translation();
      distance += step.x() * std::cos(h) + step.y() * std::sin(h);
    }
    const double lateral = -root.x() * std::sin(h) + root.y() * std::cos(h);
    lateral_min = std::min(lateral_min, lateral);
    lateral_max = std::max(lateral_max, lateral);
  }
  stats.speed = distance / clip.duration();
  stats.lateral_sway = lateral_max - lateral_min;

  FootStats& feet = stats.feet;
  feet.min_sole_height = feet.min_swing_clearance = std::numeric_limits<double>::max();
  double skate_sum = 0.0;
  int skate_count = 0;
  for (int side = 0; side < 2; ++side) {
    std::vector<std::array<Vec3, 2>> sole(static_cast<std::size_t>(n));  // heel, ball
    for (int f = 0; f < n; ++f) {
      const mocap::Transform& a = world[f][ankle[side]];
      const mocap::Transform& t = world[f][toe[side]];
      sole[f] = {a * Vec3(-dims.heel_back, 0, -dims.ankle_height), t * Vec3(0, 0, -dims.toe_height)};
      const Vec3 tip = t * Vec3(dims.toe_length, 0, -dims.toe_height);
      const double lowest = std::min({sole[f][0].z(), sole[f][1].z(), tip.z()});
      feet.min_sole_height = std::min(feet.min_sole_height, lowest);
      if (f == 0) continue;
      for (int p = 0; p < 2; ++p) {
        const bool planted = sole[f][p].z() < kPlantedHeight && sole[f - 1][p].z() < kPlantedHeight;
        if (planted)
          feet.max_sole_slide = std::max(feet.max_sole_slide, horizontal(sole[f][p], sole[f - 1][p]));
      }
      // The foot is on the floor when its lower sole point stands still.
      const int low = sole[f][0].z() < sole[f][1].z() ? 0 : 1;
      const double low_step = horizontal(sole[f][low], sole[f - 1][low]);
      if (low_step < 0.15 * dt) {
        feet.max_contact_height_error = std::max(feet.max_contact_height_error, std::abs(sole[f][low].z()));
      }
      const double toe_step =
          horizontal(world[f][toe[side]].translation(), world[f - 1][toe[side]].translation());
      if (toe_step > 1.5 * stats.speed * dt)
        feet.min_swing_clearance = std::min(feet.min_swing_clearance, lowest);
      const std::array<std::pair<int, double>, 2> joints{std::pair{ankle[side], dims.ankle_height},
                                                         std::pair{toe[side], dims.toe_height}};
      for (const auto& [j, rest_height] : joints) {
        const Vec3 now = world[f][j].translation(), before = world[f - 1][j].translation();
        const double step = horizontal(now, before);
        if (now.z() - rest_height < 0.03 && step < 0.15 * dt) {
          skate_sum += step;
          ++skate_count;
          feet.max_joint_skate = std::max(feet.max_joint_skate, step);
        }
      }
    }
  }
  feet.mean_joint_skate = skate_count > 0 ? skate_sum / skate_count : 0.0;
  return stats;
}

}  // namespace eugene::gaitgen
