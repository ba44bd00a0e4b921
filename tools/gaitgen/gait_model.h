#pragma once
// A kinematic walking model for the mannequin: the legs follow normative
// joint-angle curves (gait_curves.h), cadence follows the walk ratio, and the
// root is placed so the stance foot neither slides nor leaves the floor.
//
// How a clip is made (generate_walk):
//  1. The legs, pelvis, trunk and arms get their angles from the curves at the
//     limb's phase; the body's heading turns at the constant rate omega.
//  2. Each stance foot rolls over its heel, then over its ball (the lower of
//     the two touches the floor); that point is pinned in the world for as
//     long as it carries the foot, and the stance foot keeps one yaw (the
//     heading at mid-stance plus a toe-out) so turns twist the hip, not the
//     sole on the floor.
//  3. The root is where the single-support foot's pin puts it; in double
//     support it blends from the trailing to the leading foot's placement.
//     Both feet are held on their pins by two-bone leg IK (knee and hip), the
//     ankle keeping the foot's orientation; the IK offsets glide back to zero
//     over the swing. Root sway and bob come out of this kinematics.
//  4. The hip's sagittal swing is scaled until the root's mean speed along its
//     heading equals the requested speed (the stride the walk ratio implies).
//
// Cadence: a constant walk ratio, step length / step rate = 0.0064 m per
// (step/min) for young adults across walking speeds (N. Sekiya & H. Nagasaki,
// Gait & Posture 7:225-227, 1998), so cadence = sqrt(speed / ratio).

#include <string>
#include <vector>

#include "core/error.h"
#include "mocap/skeleton.h"
#include "tools/gaitgen/mannequin.h"

namespace eugene::gaitgen {

struct WalkSpec {
  std::string name;        // file stem of the clip
  double speed = 1.0;      // [m/s] mean forward speed of the root
  double turn_rate = 0.0;  // [rad/s] heading rate, positive turning left (+Z)
  double duration = 8.0;   // [s]
  double fps = 30.0;       // [frames/s]
};

struct GaitTiming {
  double cadence = 0.0;        // [steps/min]
  double cycle_period = 0.0;   // [s] one stride (two steps)
  double stride_length = 0.0;  // [m] speed x period
};

inline constexpr double kWalkRatio = 0.0064;     // [m/(steps/min)] Sekiya & Nagasaki 1998
inline constexpr double kStanceFraction = 0.60;  // toe-off phase (Perry & Burnfield 2010)

GaitTiming gait_timing(double speed);

// The clip of a steady walk at the spec's speed and turn rate, starting with
// the root at the origin heading along +X in left mid-stance. Deterministic:
// the same spec and dimensions give the same clip, bit for bit.
core::Result<mocap::Clip> generate_walk(const WalkSpec& spec, const MannequinDims& dims);

// One frame: the mannequin standing in its rest pose on the floor.
mocap::Clip rest_clip(const MannequinDims& dims);

// The project's default motion library (assets/motion/).
std::vector<WalkSpec> default_library();

}  // namespace eugene::gaitgen
