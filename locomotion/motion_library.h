#pragma once
// The motion library of the locomotion controller (DESIGN §4, thesis
// 4.3.2.2): the steady gait cycles of a set of clips of one skeleton, each a
// point (v, ω) of a VelocitySpace, resampled to a common normalised phase so
// that any three can be blended sample by sample.
//
// Phase. Each cycle runs from a left heel strike (phase 0) to the next; a
// piecewise-linear time warp puts the right heel strike at phase 0.5 in every
// cycle, so the feet of blended cycles strike together. The last sample wraps
// to the first: the small pose difference between a cycle's start and end is
// spread linearly over the cycle so that playing it in a loop has no jump.
//
// Mean path. A cycle's pelvis is described relative to the cycle's mean path,
// the arc of constant speed and turn rate that best fits the pelvis on the
// floor (its chord direction is the travel direction at mid-cycle). Per phase
// sample the library keeps the pelvis's offset from that path (forward surge,
// lateral sway, height) and the pelvis's world rotation with the path's yaw
// taken out; the controller puts the path on the trajectory and adds these.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "locomotion/pelvis_ancestry.h"
#include "locomotion/velocity_space.h"
#include "mocap/gait.h"
#include "mocap/roles.h"
#include "mocap/skeleton.h"

namespace eugene::locomotion {

// One cycle to leave out: the cycle index is the position in analyse_gait's
// `cycles` of the named clip (the mirrored copy's cycles are cut from the
// mirrored clip and are not affected; exclude the clip to drop both).
struct CycleKey {
  std::string clip;
  int cycle = -1;
};

struct MotionLibrarySettings {
  mocap::GaitSettings gait;
  VelocitySpaceSettings velocity_space;
  mocap::RoleMapping roles;                // role overrides for the library's skeleton
  bool add_mirrored = true;                // also use each clip mirrored (left/right swapped, ω → −ω)
  std::vector<std::string> exclude_clips;  // clip names (file stems)
  std::vector<CycleKey> exclude_cycles;
  // A foot joint within this of its resting height counts as planted; above
  // it the heel is lifting (the foot pivots on its toe) or the toe is rolling
  // off. A third of the gait contact height keeps locked feet within ±1.5 cm.
  double planted_lift = 0.01;  // [m]
  int phase_samples = 64;      // per cycle; 64 keeps 30 fps cycles of up to 2 s above their frame density
};

// Per phase sample bits of LibraryCycle::contacts: which foot joint is
// planted (low and slow in the source, within a gait-analysis foot contact).
enum ContactBit : unsigned char {
  kLeftHeel = 1,  // left ankle joint planted
  kLeftToe = 2,   // left toe joint planted (never set without a toe joint)
  kRightHeel = 4,
  kRightToe = 8,
};

struct LibraryCycle {
  std::string clip;     // source clip name
  int cycle_index = 0;  // in that clip's (or mirrored clip's) gait analysis
  bool mirrored = false;
  std::string label;    // "clip#index" or "clip#index (mirrored)"
  double v = 0.0;       // [m/s] gait analysis' mean forward speed (the velocity-space point)
  double omega = 0.0;   // [rad/s] mean heading rate, > 0 turning left
  double period = 0.0;  // [s]
  double stride = 0.0;  // [m] distance along the mean path per cycle
  // Per phase sample k, joint j: rotations[k * joints + j], local rotations,
  // except the pelvis's slot: its world rotation relative to the mean path
  // frame. Consecutive samples are sign-consistent.
  std::vector<core::Quat> rotations;
  std::vector<core::Vec3> pelvis_offset;  // [m, mean-path frame: x forward, y left, z = world height]
  std::vector<unsigned char> contacts;    // ContactBit mask per phase sample
  std::vector<core::Vec3> translations;   // [m, parent frame] per joint, the cycle's mean
};

// What happened to each clip, for messages and `mocap inspect`.
struct ClipUse {
  std::string clip;
  int cycles_used = 0;  // mirrored copies included
  std::string note;     // why it was not used, or which cycles were dropped and why
};

class MotionLibrary {
 public:
  // Every *.bvh in the directory (sorted by name) through read_bvh.
  static core::Result<MotionLibrary> load(const std::filesystem::path& directory,
                                          const MotionLibrarySettings& settings = {});
  // Clips in metres, Z up. The first clip whose roles are found fixes the
  // skeleton; clips with other joint names or hierarchy are left out.
  // kBadInput when fewer than three usable cycles remain or their (v, ω) are
  // collinear; the message lists every clip and why it was or was not used.
  static core::Result<MotionLibrary> build(const std::vector<mocap::Clip>& clips,
                                           const MotionLibrarySettings& settings = {});

  const mocap::Skeleton& skeleton() const { return skeleton_; }
  const mocap::JointRoles& roles() const { return roles_; }
  int joint_count() const { return skeleton_.size(); }
  int phase_samples() const { return phase_samples_; }
  // Indexed by the velocity-space point id.
  const std::vector<LibraryCycle>& cycles() const { return cycles_; }
  const VelocitySpace& velocity_space() const { return *space_; }
  const VelocityHull& hull() const { return space_->hull(); }  // for the planner
  const std::vector<ClipUse>& clip_uses() const { return uses_; }
  // A one-paragraph account of clip_uses().
  std::string summary() const;

  // The standing pose, in the cycle layout (locomotion/standing_pose.h): the
  // upper body of a double-support sample of the slowest cycle, both feet
  // flat under the hips, sway and surge removed.
  const std::vector<core::Quat>& standing_rotations() const { return standing_rotations_; }
  const core::Vec3& standing_pelvis_offset() const { return standing_pelvis_; }
  // ContactBit mask of the joints down in it: both heels and both toes.
  unsigned char standing_contacts() const { return standing_contacts_; }

  // Joints from the root down to the pelvis's parent, root first, with their
  // local transforms fixed to the first clip's first frame: the pelvis carries
  // the motion (in the Bandai Namco files a static root sits above it).
  const PelvisAncestry& pelvis_ancestry() const { return ancestry_; }

  // Resting heights of the foot joints in the sources [m, world z]: where a
  // planted ankle or toe sits (for contact-height checks).
  double ankle_rest_height() const { return ankle_rest_height_; }
  double toe_rest_height() const { return toe_rest_height_; }

 private:
  MotionLibrary() = default;

  mocap::Skeleton skeleton_;
  mocap::JointRoles roles_;
  int phase_samples_ = 64;
  std::vector<LibraryCycle> cycles_;
  std::optional<VelocitySpace> space_;  // always set once built
  std::vector<ClipUse> uses_;
  std::vector<core::Quat> standing_rotations_;
  unsigned char standing_contacts_ = 0;
  core::Vec3 standing_pelvis_ = core::Vec3::Zero();
  PelvisAncestry ancestry_;
  double ankle_rest_height_ = 0.0;
  double toe_rest_height_ = 0.0;
};

}  // namespace eugene::locomotion
