#pragma once
// The locomotion controller (DESIGN §4, thesis 4.3.2.2, Pettré & Laumond
// 2006): a trajectory's (v, ω) per frame picks three library cycles and their
// weights in the velocity space; the cycles are blended at a phase that
// advances continuously; the pelvis follows the trajectory; planted feet are
// locked with two-bone IK.
//
// Phase. The blended cycle covers `blended stride` metres per cycle; the
// phase advances by v · dt / stride per frame (distance matching), so planted
// feet move with the ground rather than slide. Its cadence relative to the
// blended cycle's own (v / stride · blended period) is the play rate; it is 1
// inside the velocity-space hull and reported where the trajectory leaves it.
//
// Slow and rest. The play rate does not go below the velocity space's
// min_play_rate: slower than that (starting and stopping), the pose blends
// toward the library's standing pose (a double-support frame) by the share
// that shortens the stride to the speed, and distance matching uses the
// shortened stride. Below rest_speed the blend goes on to standing, fully at
// v = 0; once that blend dominates, both feet are planted and the phase holds:
// a stop freezes the step where it is and the standing blend sets the swing
// foot down; a start from rest begins at phase 0 (left heel strike, double
// support), next to the standing pose.
//
// Root. The pelvis's floor position and yaw are put on the trajectory sample
// of the same frame, plus the blended in-cycle sway, surge (both scaled),
// height and yaw oscillation relative to the cycle's mean path. Joints above
// the pelvis keep the library's fixed values (MotionLibrary::pelvis_ancestry()).
//
// Feet. Once the whole blended motion is made, foot locking (foot_lock.h)
// plans every contact at once: the joints the contact vote plants, and those
// the blend has low and slow by DESIGN §5 (both frames of each such pair),
// so the skate figure measures joints that locking holds. A stop's frozen
// step is closed by settling steps (settling_step.h) before the feet are
// locked.

#include <string>
#include <vector>

#include "core/error.h"
#include "locomotion/foot_lock.h"
#include "locomotion/motion_library.h"
#include "locomotion/quality.h"
#include "locomotion/settling_step.h"
#include "locomotion/trajectory.h"
#include "locomotion/velocity_hull.h"
#include "mocap/skeleton.h"

namespace eugene::locomotion {

struct LocomotionSettings {
  double weight_smoothing = 0.2;  // [s] standard deviation of the Gaussian weight filter
  double rest_speed = 0.3;        // [m/s] below it the pose blends toward standing
  double start_phase = 0.0;       // [0, 1) phase at the first frame
  // Scale of the blended lateral sway of the pelvis. Captured sway (about 2
  // cm RMS in the Bandai Namco walks) is itself path error by the DESIGN §5
  // measure; 0.7 keeps most of the look within its 2 cm RMS budget.
  double sway_scale = 0.7;
  // Scale of the blended forward oscillation of the pelvis (surge). Without
  // it the pelvis keeps the trajectory's speed and planted feet slide back
  // and forth by the surge (±4 cm in the project's library at 1.5 m/s), so
  // pins lie farther from the hips and heels peel early; with all of it, the
  // surge is path error (RMS up to 3.3 cm). 0.3 keeps the path within 2 cm
  // RMS.
  double forward_surge = 0.3;
  bool foot_locking = true;  // off: the contacts reported are the vote's (standing: the standing pose's)
  // Trajectory validation limits (locomotion::validate).
  double max_speed = 3.0;      // [m/s]
  double max_turn_rate = 6.0;  // [rad/s]
};

struct LocomotionReport {
  int frames = 0;
  int outside_hull_frames = 0;  // (v, ω) outside the velocity-space hull, projected onto it
  // Of those, the frames the library does not cover: all but the speed
  // ramps below its slowest cycle (starting and stopping, where shortened
  // steps cover them by design), with the (v, |ω|) asked on them.
  int uncovered_frames = 0;
  Interval uncovered_speed;              // [m/s] smallest and largest v asked on them
  double uncovered_max_abs_omega = 0.0;  // [rad/s]
  Interval library_speed;                // [m/s] the hull's speed range
  double library_max_abs_omega = 0.0;    // [rad/s] the hull's largest |ω|
  int play_rate_clamped_frames = 0;      // of those, the speed was beyond what the play-rate bounds cover
  double min_play_rate = 1.0;            // cadence relative to the blended cycle's, walking frames only
  double max_play_rate = 1.0;
  int rest_frames = 0;  // frames standing still (both feet planted, phase held)
  FootLockStats foot_lock;
  // Continuity: the largest frame-to-frame change of a joint's local rotation.
  double max_joint_step_rad = 0.0;
  int max_joint_step_frame = -1;  // the later frame
  int max_joint_step_joint = -1;
};

// Share of a trajectory's frames beyond which a library is said not to
// cover it.
constexpr double kUncoveredShareWarning = 0.10;

// The warning for a report whose uncovered frames exceed
// kUncoveredShareWarning: the speeds asked and the library's range in one
// line; empty when the library covers the trajectory.
std::string hull_coverage_warning(const LocomotionReport& report);

struct LocomotionResult {
  mocap::Clip clip;  // on the library skeleton, at the trajectory's fps, metres, Z up
  // Per frame, 1 where the foot was pinned: the contacts the motion was built
  // with (pass them to foot_skate).
  std::vector<unsigned char> left_contact, right_contact;
  // Per frame and joint: 1 where the ankle (heel) or the toe was pinned. The
  // DESIGN §5 skate is per joint: a rolling heel at heel-off is not planted.
  std::vector<unsigned char> left_heel, left_toe, right_heel, right_toe;
  // The DESIGN §5 contacts (low and slow joints) of the blended motion before
  // foot locking: the skate figure of DESIGN §5 is foot_skate(clip, roles,
  // design_contacts).
  JointContacts design_contacts;
  std::vector<double> phase;  // [0, 1) per frame
  // The steps that brought the feet together at each stop (settling_step.h);
  // their frames are not in design_contacts for the stepping foot.
  std::vector<SettlingStep> settling_steps;
  LocomotionReport report;
};

// kBadInput when the trajectory fails validate() (the reason names the frame).
core::Result<LocomotionResult> animate_locomotion(const Trajectory& trajectory, const MotionLibrary& library,
                                                  const LocomotionSettings& settings = {});

// The controller's standing pose as a pose of the library's skeleton (a
// walker at rest), which every library has, unlike a standing rest pose in
// its files: what arms, reach and body are measured on. The first frame of
// a walker held still at `fps` [frames/s].
core::Result<mocap::Pose> standing_skeleton_pose(const MotionLibrary& library, double fps = 30.0);

}  // namespace eugene::locomotion
