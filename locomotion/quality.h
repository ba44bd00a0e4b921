#pragma once
// Quality figures of DESIGN §5, with one definition shared by tests,
// benchmarks and reports. All figures are measured on a finished clip.

#include <vector>

#include "locomotion/trajectory.h"
#include "mocap/roles.h"
#include "mocap/skeleton.h"

namespace eugene::locomotion {

struct ContactThresholds {
  double height = 0.03;         // [m] above the joint's planted height
  double speed = 0.15;          // [m/s], horizontal
  double reference_fps = 30.0;  // per-frame figures are expressed at this rate
};

// Per frame, 1 where the foot is planted, for one foot.
using ContactFlags = std::vector<unsigned char>;

struct FootSkate {
  double mean_mm = 0.0;  // [mm/frame at reference_fps] horizontal slide while planted
  double max_mm = 0.0;
  int contact_frames = 0;  // frame pairs measured, both feet together
};

// Foot skate of the ankle and toe joints of both legs. A joint counts as
// planted on the frame pairs where `planted` says so for its foot; pass the
// contacts the motion was built with (before foot locking), because contacts
// detected on the result itself would skip a foot that slides fast. When
// `planted` is empty, the DESIGN §5 thresholds on the clip itself decide.
FootSkate foot_skate(const mocap::Clip& clip, const mocap::JointRoles& roles,
                     const ContactFlags& left_planted = {}, const ContactFlags& right_planted = {},
                     const ContactThresholds& thresholds = {});

// Per frame and foot joint, 1 where that joint is planted: a heel rolling up
// at heel-off is not planted while its toe still is.
struct JointContacts {
  ContactFlags left_heel, left_toe, right_heel, right_toe;
};

// The height [m] a joint has when planted, from its heights over a clip: the
// 5th percentile, robust to a few frames of noise (0 for none).
double planted_height(std::vector<double> heights);

// The DESIGN §5 contacts of a clip per foot joint: low (within the height
// threshold of the joint's planted height) and slow. Detect them on the motion
// before foot locking and measure the locked motion's skate with them.
JointContacts detect_contacts(const mocap::Clip& clip, const mocap::JointRoles& roles,
                              const ContactThresholds& thresholds = {});

// Foot skate with planted flags per joint (ankle = heel, toe).
FootSkate foot_skate(const mocap::Clip& clip, const mocap::JointRoles& roles, const JointContacts& planted,
                     const ContactThresholds& thresholds = {});

struct ContactHeight {
  double max_abs_error_m = 0.0;  // [m] largest |height - planted reference| on planted frames
  double mean_error_m = 0.0;     // [m] signed mean
};

// How far planted feet are from the floor: on planted frames, the lowest of
// the foot's ankle and toe heights minus that joint's planted height in the
// source (reference_ankle_height, reference_toe_height [m above the floor]).
ContactHeight contact_height(const mocap::Clip& clip, const mocap::JointRoles& roles,
                             const ContactFlags& left_planted, const ContactFlags& right_planted,
                             double reference_ankle_height, double reference_toe_height);

// The same with planted flags per joint: each planted joint's height against
// its own reference.
ContactHeight contact_height(const mocap::Clip& clip, const mocap::JointRoles& roles,
                             const JointContacts& planted, double reference_ankle_height,
                             double reference_toe_height);

struct PathError {
  double rms_cm = 0.0;  // [cm] root on the floor vs the trajectory
  double max_cm = 0.0;
  double max_heading_deg = 0.0;  // [deg] body heading vs the trajectory heading
};

// Root = pelvis projected on the floor, frame by frame against the trajectory
// sample of the same index. Body heading = the pelvis forward direction
// averaged over heading_window_s, because the pelvis naturally yaws a few
// degrees either way within each step and a viewer reads the mean.
PathError path_error(const mocap::Clip& clip, const mocap::JointRoles& roles, const Trajectory& trajectory,
                     double heading_window_s = 1.0);

struct Continuity {
  double max_joint_step_rad = 0.0;  // [rad] largest local rotation change between frames
  double max_angular_speed = 0.0;   // [rad/s] the same, divided by the frame time
  double max_root_step_m = 0.0;     // [m] largest joint translation change between frames
  int worst_joint = -1;
  int worst_frame = -1;  // the later frame of the worst pair
};

Continuity continuity(const mocap::Clip& clip);

// Pelvis forward direction on the floor [rad]: (left hip - right hip) x up.
double pelvis_heading(const std::vector<core::Vec3>& joint_world_positions, const mocap::JointRoles& roles);

}  // namespace eugene::locomotion
