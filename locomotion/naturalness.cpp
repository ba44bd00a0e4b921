#include "locomotion/naturalness.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace eugene::locomotion {
namespace {

using Positions = std::vector<std::vector<core::Vec3>>;  // [frame][joint] [m, world]

Positions positions_of(const mocap::Clip& clip) {
  Positions positions(clip.frames.size());
  std::vector<core::Transform> world;
  for (std::size_t f = 0; f < clip.frames.size(); ++f) {
    mocap::forward_kinematics(clip.skeleton, clip.frames[f], world);
    for (const core::Transform& t : world) positions[f].push_back(t.translation());
  }
  return positions;
}

std::array<int, 4> foot_joints(const mocap::JointRoles& roles) {
  return {roles.left_leg.ankle, roles.left_leg.toe, roles.right_leg.ankle, roles.right_leg.toe};
}

std::vector<double> planted_foot_heights(const Positions& positions, const mocap::JointRoles& roles,
                                         int joints) {
  std::vector<double> planted(static_cast<std::size_t>(joints), 0.0);
  for (int joint : foot_joints(roles)) {
    if (joint < 0 || positions.empty()) continue;
    std::vector<double> heights;
    for (const auto& frame : positions) heights.push_back(frame[joint].z());
    planted[joint] = planted_height(std::move(heights));
  }
  return planted;
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto mid = values.begin() + static_cast<long>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

// The shape over frames already chosen: stance frames per leg decided by the
// DESIGN §5 contacts of the clip itself.
GaitShape shape_of(const mocap::Clip& clip, const mocap::JointRoles& roles,
                   const std::vector<unsigned char>& walking) {
  const auto positions = positions_of(clip);
  const JointContacts contacts = detect_contacts(clip, roles);
  GaitShape shape;
  double smallest = std::numeric_limits<double>::infinity();
  std::vector<double> pelvis;
  for (std::size_t f = 0; f < positions.size(); ++f) {
    if (!walking[f]) continue;
    ++shape.frames;
    pelvis.push_back(positions[f][roles.pelvis].z());
    for (const auto& [leg, heel, toe] :
         {std::tuple{&roles.left_leg, &contacts.left_heel, &contacts.left_toe},
          std::tuple{&roles.right_leg, &contacts.right_heel, &contacts.right_toe}}) {
      const bool stance = (!heel->empty() && (*heel)[f]) || (!toe->empty() && (*toe)[f]);
      if (!stance) continue;
      ++shape.stance_frames;
      smallest = std::min(smallest, knee_flexion(positions[f], *leg));
    }
  }
  shape.min_stance_knee_deg = std::isfinite(smallest) ? core::rad_to_deg(smallest) : 0.0;
  shape.median_pelvis_height_m = median(pelvis);
  return shape;
}

}  // namespace

std::vector<double> planted_foot_heights(const mocap::Clip& clip, const mocap::JointRoles& roles) {
  return planted_foot_heights(positions_of(clip), roles, clip.skeleton.size());
}

double knee_flexion(const std::vector<core::Vec3>& p, const mocap::LegRoles& leg) {
  const core::Vec3 thigh = p[leg.knee] - p[leg.hip], shank = p[leg.ankle] - p[leg.knee];
  const double n = thigh.norm() * shank.norm();
  if (n < 1e-12) return 0.0;
  return std::acos(std::clamp(thigh.dot(shank) / n, -1.0, 1.0));
}

GaitShape gait_shape(const mocap::Clip& clip, const mocap::JointRoles& roles, const Trajectory& trajectory,
                     double min_speed) {
  std::vector<unsigned char> walking(clip.frames.size(), 0);
  for (std::size_t f = 0; f < walking.size() && f < trajectory.samples.size(); ++f)
    walking[f] = trajectory.samples[f].v >= min_speed;
  return shape_of(clip, roles, walking);
}

double median_walking_speed(const Trajectory& trajectory, double min_speed) {
  std::vector<double> speeds;
  for (const TrajectorySample& s : trajectory.samples)
    if (s.v >= min_speed) speeds.push_back(s.v);
  return median(std::move(speeds));
}

GaitShape source_gait_shape(const MotionLibrary& library, double speed, double speed_window) {
  // The cycles nearest in speed among those walked straight.
  std::vector<const LibraryCycle*> straight;
  for (const LibraryCycle& cycle : library.cycles())
    if (std::abs(cycle.omega) < 0.3) straight.push_back(&cycle);
  if (straight.empty()) return {};
  double nearest = std::numeric_limits<double>::infinity();
  for (const LibraryCycle* cycle : straight) nearest = std::min(nearest, std::abs(cycle->v - speed));
  const double window = std::max(speed_window, nearest + 1e-9);
  // Each cycle as a clip of its phase samples walked along its straight mean
  // path, posed as the controller poses a frame: the joints above the
  // pelvis fixed, the pelvis's slot its rotation relative to the path.
  const mocap::Skeleton& skeleton = library.skeleton();
  const int joints = skeleton.size();
  const int pelvis_joint = library.roles().pelvis;
  GaitShape best;
  double smallest = std::numeric_limits<double>::infinity();
  std::vector<double> pelvis;
  for (const LibraryCycle* cycle : straight) {
    if (std::abs(cycle->v - speed) > window) continue;
    mocap::Clip clip;
    clip.skeleton = skeleton;
    clip.fps = library.phase_samples() / std::max(cycle->period, 1e-3);
    const int samples = static_cast<int>(cycle->pelvis_offset.size());
    for (int k = 0; k < samples; ++k) {
      mocap::Pose pose = mocap::rest_pose(skeleton);
      for (int j = 0; j < joints; ++j) {
        pose.rotations[j] = cycle->rotations[k * joints + j];
        pose.translations[j] = cycle->translations[j];
      }
      const core::Vec3 along(cycle->stride * k / samples, 0.0, 0.0);
      library.pelvis_ancestry().place(pose, pelvis_joint, cycle->rotations[k * joints + pelvis_joint],
                                      cycle->pelvis_offset[k] + along);
      clip.frames.push_back(std::move(pose));
    }
    const GaitShape shape =
        shape_of(clip, library.roles(), std::vector<unsigned char>(clip.frames.size(), 1));
    if (shape.stance_frames == 0) continue;
    smallest = std::min(smallest, shape.min_stance_knee_deg);
    best.stance_frames += shape.stance_frames;
    pelvis.push_back(shape.median_pelvis_height_m);
    best.frames += shape.frames;
  }
  best.min_stance_knee_deg = std::isfinite(smallest) ? smallest : 0.0;
  best.median_pelvis_height_m = median(pelvis);
  return best;
}

FloorSlide floor_slide(const mocap::Clip& clip, const mocap::JointRoles& roles, double tolerance,
                       double limit) {
  const Positions positions = positions_of(clip);
  const std::vector<double> planted = planted_foot_heights(positions, roles, clip.skeleton.size());
  FloorSlide slide;
  for (int joint : foot_joints(roles)) {
    if (joint < 0 || positions.empty()) continue;
    const double floor = planted[joint] + tolerance;
    double travel = 0.0;
    int first = -1;
    const auto close_run = [&](int last) {
      if (first < 0) return;
      ++slide.runs;
      if (100.0 * travel > slide.worst_cm) {
        slide.worst_cm = 100.0 * travel;
        slide.worst_joint = joint;
        slide.worst_first = first;
        slide.worst_last = last;
      }
      if (travel > limit) ++slide.runs_over_limit;
      first = -1;
      travel = 0.0;
    };
    for (std::size_t f = 0; f < positions.size(); ++f) {
      if (positions[f][joint].z() > floor) {
        close_run(static_cast<int>(f) - 1);
        continue;
      }
      if (first >= 0) travel += (positions[f][joint] - positions[f - 1][joint]).head<2>().norm();
      if (first < 0) first = static_cast<int>(f);
    }
    close_run(static_cast<int>(positions.size()) - 1);
  }
  return slide;
}

RestPoses rest_poses(const mocap::Clip& clip, const mocap::JointRoles& roles, const Trajectory& trajectory,
                     double flat) {
  const Positions positions = positions_of(clip);
  const std::vector<double> planted = planted_foot_heights(positions, roles, clip.skeleton.size());
  RestPoses rest;
  rest.min_feet_apart_m = std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < positions.size() && f < trajectory.samples.size(); ++f) {
    if (trajectory.samples[f].v != 0.0 || trajectory.samples[f].omega != 0.0) continue;
    ++rest.frames;
    double lift = 0.0;
    for (int joint : foot_joints(roles))
      if (joint >= 0) lift = std::max(lift, positions[f][joint].z() - planted[joint]);
    if (lift > flat) ++rest.frames_not_flat;
    rest.worst_lift_m = std::max(rest.worst_lift_m, lift);
    const double apart =
        (positions[f][roles.left_leg.ankle] - positions[f][roles.right_leg.ankle]).head<2>().norm();
    rest.min_feet_apart_m = std::min(rest.min_feet_apart_m, apart);
    rest.max_feet_apart_m = std::max(rest.max_feet_apart_m, apart);
  }
  if (rest.frames == 0) rest.min_feet_apart_m = 0.0;
  return rest;
}

}  // namespace eugene::locomotion
