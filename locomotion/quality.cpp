#include "locomotion/quality.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace eugene::locomotion {
namespace {

using core::Vec2;

std::vector<std::vector<core::Vec3>> all_joint_positions(const mocap::Clip& clip) {
  std::vector<std::vector<core::Vec3>> positions(clip.frames.size());
  for (std::size_t f = 0; f < clip.frames.size(); ++f) {
    joint_positions(clip.skeleton, clip.frames[f], positions[f]);
  }
  return positions;
}

double joint_planted_height(const std::vector<std::vector<core::Vec3>>& positions, int joint) {
  std::vector<double> heights;
  heights.reserve(positions.size());
  for (const auto& frame : positions) heights.push_back(frame[joint].z());
  return locomotion::planted_height(std::move(heights));
}

ContactFlags detect_planted(const std::vector<std::vector<core::Vec3>>& positions, int joint, double fps,
                            const ContactThresholds& thresholds) {
  ContactFlags planted(positions.size(), 0);
  const double floor = joint_planted_height(positions, joint);
  for (std::size_t f = 1; f < positions.size(); ++f) {
    const core::Vec3 step = positions[f][joint] - positions[f - 1][joint];
    const double speed = step.head<2>().norm() * fps;
    const bool low = positions[f][joint].z() - floor < thresholds.height;
    planted[f] = low && speed < thresholds.speed;
  }
  return planted;
}

void accumulate_skate(const std::vector<std::vector<core::Vec3>>& positions, int joint,
                      const ContactFlags& planted, double scale_to_reference, double& sum, double& max,
                      int& count) {
  if (joint < 0) return;
  for (std::size_t f = 1; f < positions.size() && f < planted.size(); ++f) {
    if (!planted[f] || !planted[f - 1]) continue;
    const double slide =
        (positions[f][joint] - positions[f - 1][joint]).head<2>().norm() * scale_to_reference;
    sum += slide;
    max = std::max(max, slide);
    ++count;
  }
}

}  // namespace

double planted_height(std::vector<double> heights) {
  if (heights.empty()) return 0.0;
  const auto nth = heights.begin() + static_cast<long>(heights.size() / 20);
  std::nth_element(heights.begin(), nth, heights.end());
  return *nth;
}

double pelvis_heading(const std::vector<core::Vec3>& joint_world_positions, const mocap::JointRoles& roles) {
  const core::Vec3 across =
      joint_world_positions[roles.left_leg.hip] - joint_world_positions[roles.right_leg.hip];
  const core::Vec3 forward = across.cross(core::Vec3::UnitZ());
  return std::atan2(forward.y(), forward.x());
}

FootSkate foot_skate(const mocap::Clip& clip, const mocap::JointRoles& roles,
                     const ContactFlags& left_planted, const ContactFlags& right_planted,
                     const ContactThresholds& thresholds) {
  const auto positions = all_joint_positions(clip);
  const auto flags = [&](int joint, const ContactFlags& given) {
    if (joint < 0) return ContactFlags{};
    return given.empty() ? detect_planted(positions, joint, clip.fps, thresholds) : given;
  };
  const JointContacts planted{
      flags(roles.left_leg.ankle, left_planted), flags(roles.left_leg.toe, left_planted),
      flags(roles.right_leg.ankle, right_planted), flags(roles.right_leg.toe, right_planted)};
  return foot_skate(clip, roles, planted, thresholds);
}

JointContacts detect_contacts(const mocap::Clip& clip, const mocap::JointRoles& roles,
                              const ContactThresholds& thresholds) {
  const auto positions = all_joint_positions(clip);
  const auto flags = [&](int joint) {
    return joint < 0 ? ContactFlags{} : detect_planted(positions, joint, clip.fps, thresholds);
  };
  return {flags(roles.left_leg.ankle), flags(roles.left_leg.toe), flags(roles.right_leg.ankle),
          flags(roles.right_leg.toe)};
}

FootSkate foot_skate(const mocap::Clip& clip, const mocap::JointRoles& roles, const JointContacts& planted,
                     const ContactThresholds& thresholds) {
  const auto positions = all_joint_positions(clip);
  const double scale = 1000.0 * clip.fps / thresholds.reference_fps;
  double sum = 0.0, max = 0.0;
  int count = 0;
  accumulate_skate(positions, roles.left_leg.ankle, planted.left_heel, scale, sum, max, count);
  accumulate_skate(positions, roles.left_leg.toe, planted.left_toe, scale, sum, max, count);
  accumulate_skate(positions, roles.right_leg.ankle, planted.right_heel, scale, sum, max, count);
  accumulate_skate(positions, roles.right_leg.toe, planted.right_toe, scale, sum, max, count);
  FootSkate skate;
  skate.contact_frames = count;
  skate.mean_mm = count > 0 ? sum / count : 0.0;
  skate.max_mm = max;
  return skate;
}

ContactHeight contact_height(const mocap::Clip& clip, const mocap::JointRoles& roles,
                             const JointContacts& planted, double reference_ankle_height,
                             double reference_toe_height) {
  ContactHeight result;
  std::vector<core::Vec3> positions;
  double sum = 0.0;
  int count = 0;
  const auto measure = [&](std::size_t f, int joint, const ContactFlags& flags, double reference) {
    if (joint < 0 || f >= flags.size() || !flags[f]) return;
    const double error = positions[joint].z() - reference;
    result.max_abs_error_m = std::max(result.max_abs_error_m, std::abs(error));
    sum += error;
    ++count;
  };
  for (std::size_t f = 0; f < clip.frames.size(); ++f) {
    joint_positions(clip.skeleton, clip.frames[f], positions);
    measure(f, roles.left_leg.ankle, planted.left_heel, reference_ankle_height);
    measure(f, roles.left_leg.toe, planted.left_toe, reference_toe_height);
    measure(f, roles.right_leg.ankle, planted.right_heel, reference_ankle_height);
    measure(f, roles.right_leg.toe, planted.right_toe, reference_toe_height);
  }
  result.mean_error_m = count > 0 ? sum / count : 0.0;
  return result;
}

ContactHeight contact_height(const mocap::Clip& clip, const mocap::JointRoles& roles,
                             const ContactFlags& left_planted, const ContactFlags& right_planted,
                             double reference_ankle_height, double reference_toe_height) {
  ContactHeight result;
  std::vector<core::Vec3> positions;
  double sum = 0.0;
  int count = 0;
  for (std::size_t f = 0; f < clip.frames.size(); ++f) {
    joint_positions(clip.skeleton, clip.frames[f], positions);
    for (const mocap::LegRoles* leg : {&roles.left_leg, &roles.right_leg}) {
      const ContactFlags& planted = leg == &roles.left_leg ? left_planted : right_planted;
      if (f >= planted.size() || !planted[f]) continue;
      // The foot rests on whichever of heel (ankle) and toe is nearer the floor.
      double error = positions[leg->ankle].z() - reference_ankle_height;
      if (leg->toe >= 0) {
        const double toe_error = positions[leg->toe].z() - reference_toe_height;
        error = std::min(error, toe_error);
      }
      result.max_abs_error_m = std::max(result.max_abs_error_m, std::abs(error));
      sum += error;
      ++count;
    }
  }
  result.mean_error_m = count > 0 ? sum / count : 0.0;
  return result;
}

PathError path_error(const mocap::Clip& clip, const mocap::JointRoles& roles, const Trajectory& trajectory,
                     double heading_window_s) {
  PathError error;
  const std::size_t frames = std::min(clip.frames.size(), trajectory.samples.size());
  if (frames == 0) return error;
  std::vector<core::Vec3> positions;
  std::vector<core::Vec2> forward(frames);  // unit heading vectors, averaged below
  double sum_sq = 0.0;
  for (std::size_t f = 0; f < frames; ++f) {
    joint_positions(clip.skeleton, clip.frames[f], positions);
    const core::Vec2 root = positions[roles.pelvis].head<2>();
    const double distance = (root - trajectory.samples[f].position).norm();
    sum_sq += distance * distance;
    error.max_cm = std::max(error.max_cm, 100.0 * distance);
    const double heading = pelvis_heading(positions, roles);
    forward[f] = core::Vec2(std::cos(heading), std::sin(heading));
  }
  error.rms_cm = 100.0 * std::sqrt(sum_sq / static_cast<double>(frames));
  const int half = std::max(0, static_cast<int>(std::lround(0.5 * heading_window_s * clip.fps)));
  for (std::size_t f = 0; f < frames; ++f) {
    // Near the ends the window keeps its length and shifts inward: a window
    // cut short would average only part of a step's pelvis yaw.
    const int last = static_cast<int>(frames) - 1;
    const int width = std::min(2 * half, last);
    const int lo = std::clamp(static_cast<int>(f) - half, 0, last - width);
    const int hi = lo + width;
    core::Vec2 mean = core::Vec2::Zero();
    core::Vec2 planned_mean = core::Vec2::Zero();
    for (int g = lo; g <= hi; ++g) {
      mean += forward[g];
      const double planned = trajectory.samples[g].heading;
      planned_mean += core::Vec2(std::cos(planned), std::sin(planned));
    }
    // The planned heading is averaged over the same window, so a turning
    // trajectory is compared like with like.
    const double body = std::atan2(mean.y(), mean.x());
    const double planned = std::atan2(planned_mean.y(), planned_mean.x());
    error.max_heading_deg =
        std::max(error.max_heading_deg, std::abs(core::rad_to_deg(core::wrap_angle(body - planned))));
  }
  return error;
}

Continuity continuity(const mocap::Clip& clip) {
  Continuity result;
  for (int f = 1; f < clip.frame_count(); ++f) {
    const mocap::Pose& previous = clip.frames[f - 1];
    const mocap::Pose& current = clip.frames[f];
    for (int j = 0; j < clip.skeleton.size(); ++j) {
      const double step = core::rotation_angle_between(previous.rotations[j], current.rotations[j]);
      if (step > result.max_joint_step_rad) {
        result.max_joint_step_rad = step;
        result.worst_joint = j;
        result.worst_frame = f;
      }
    }
    // Any joint may carry translation (the root, or a pelvis under a static root).
    for (int j = 0; j < clip.skeleton.size(); ++j) {
      result.max_root_step_m =
          std::max(result.max_root_step_m, (current.translations[j] - previous.translations[j]).norm());
    }
  }
  result.max_angular_speed = result.max_joint_step_rad * clip.fps;
  return result;
}

}  // namespace eugene::locomotion
