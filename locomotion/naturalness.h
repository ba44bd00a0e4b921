#pragma once
// Figures that look at a walk as an animator does (docs/report-figures.md): knee and
// pelvis against the source cycles, feet sliding at floor height whatever
// their speed, and the poses of standing frames.

#include <vector>

#include "locomotion/motion_library.h"
#include "locomotion/quality.h"
#include "locomotion/trajectory.h"
#include "mocap/roles.h"
#include "mocap/skeleton.h"

namespace eugene::locomotion {

// [rad] knee flexion of a leg: 0 when hip, knee and ankle are in line.
double knee_flexion(const std::vector<core::Vec3>& joint_world_positions, const mocap::LegRoles& leg);

// The shape of a walk: the smallest knee flexion while a foot is planted
// (stance) and the pelvis height, over the frames walked at `min_speed` or
// faster.
struct GaitShape {
  double min_stance_knee_deg = 0.0;     // [deg] smallest over both legs
  double median_pelvis_height_m = 0.0;  // [m] above the floor (z = 0)
  int frames = 0;                       // walking frames measured (0: the figures mean nothing)
  int stance_frames = 0;                // of those, with a foot planted, for the knee (0: it means nothing)
};
GaitShape gait_shape(const mocap::Clip& clip, const mocap::JointRoles& roles, const Trajectory& trajectory,
                     double min_speed = 0.3);

// [m/s] the median speed of the frames walked at `min_speed` or faster (0
// when none are).
double median_walking_speed(const Trajectory& trajectory, double min_speed = 0.3);

// The same on the library's own cycles walked straight (|omega| < 0.3 rad/s)
// within `speed_window` [m/s] of `speed` (the nearest cycles when none are):
// the reference an output at that speed is held to.
GaitShape source_gait_shape(const MotionLibrary& library, double speed, double speed_window = 0.15);

// Per joint, the height [m] each ankle and toe joint keeps when planted in
// the clip (planted_height of its heights); 0 for every other joint.
std::vector<double> planted_foot_heights(const mocap::Clip& clip, const mocap::JointRoles& roles);

// Floor slide: for each ankle and toe joint, the runs of frames in which it
// is at most `tolerance` [m] above its planted height (the 5th percentile of
// its height over the clip), and the horizontal travel of each run.
struct FloorSlide {
  int runs = 0;
  int runs_over_limit = 0;  // runs travelling more than `limit`
  double worst_cm = 0.0;    // [cm] the longest travel of a run
  int worst_joint = -1;     // its joint and frames, -1 when there is no run
  int worst_first = -1, worst_last = -1;
};
FloorSlide floor_slide(const mocap::Clip& clip, const mocap::JointRoles& roles, double tolerance = 0.003,
                       double limit = 0.03);

// Standing frames (the trajectory's speed 0 at the start, the end and holds):
// both feet flat (heel and toe within `flat` [m] of their planted heights)
// and side by side.
struct RestPoses {
  int frames = 0;             // standing frames measured
  int frames_not_flat = 0;    // a heel or toe higher than `flat` above its planted height
  double worst_lift_m = 0.0;  // [m] the highest such heel or toe
  double min_feet_apart_m = 0.0, max_feet_apart_m = 0.0;  // [m] ankle to ankle on the floor
};
RestPoses rest_poses(const mocap::Clip& clip, const mocap::JointRoles& roles, const Trajectory& trajectory,
                     double flat = 0.01);

}  // namespace eugene::locomotion
