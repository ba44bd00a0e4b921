#pragma once
// Gait analysis (DESIGN §4, §5): foot contacts per frame, heel strikes, and
// gait cycles cut at the left heel strike, each with its average velocity
// (v, ω) and the feet's contact intervals in normalised phase — the points of
// the velocity space and the sync markers that blending needs.
//
// The floor and the foot points. A foot is tracked by two points, its ankle
// joint and (when the skeleton has one) its toe joint. Joints are not on the
// floor — a planted ankle is 8–10 cm above it — so each point's own resting
// height is estimated from the clip as a low percentile of its height over all
// frames (a walking foot is planted most of the time, so the low percentile is
// its planted height). A point is in contact when it is within contact_height
// of its resting height and its horizontal speed is below contact_speed; the
// foot is in contact when either point is (heel first, toe last, so the
// union spans heel strike to toe-off). `floor_height` is the lowest resting
// height of any foot point: the floor plus that joint's radius, for reports.
//
// Speeds are central differences over a fixed time span and the median filter
// has a fixed duration, so 30 fps and 120 fps clips are treated alike.

#include <string>
#include <vector>

#include "core/error.h"
#include "core/geometry.h"
#include "mocap/roles.h"
#include "mocap/skeleton.h"

namespace eugene::mocap {

struct GaitSettings {
  double contact_height = 0.03;  // [m] above the point's resting height (DESIGN §5)
  double contact_speed = 0.15;   // [m/s] horizontal (DESIGN §5)
  // A planted point is released only beyond this multiple of both limits:
  // in push-off the toe joint (at the ball of the foot) rises 2-3 cm and
  // creeps at 0.15-0.2 m/s before the foot leaves, which would otherwise end
  // the stance a fifth of a cycle early in fast walks.
  double release_factor = 2.0;
  double rest_percentile = 0.05;    // [0..1] of a point's heights taken as its resting height
  double speed_span = 1.0 / 15.0;   // [s] central-difference span for speeds
  double median_window = 0.15;      // [s] contact median filter; removes flicker shorter than half of it
  double min_cycle_duration = 0.5;  // [s] shorter cycles are noise, not steps
  double max_cycle_duration = 2.5;  // [s] longer ones contain a pause
  double max_double_support = 0.6;  // [s] both feet planted longer than this is a pause
  // The root's forward speed (mean over one step) at the cycle's slower end
  // must be at least this fraction of that at its faster end; less is a
  // start or a stop.
  double min_end_speed_ratio = 0.5;
};

// An interval of normalised phase [0, 1); end < start means it wraps past 1.
struct PhaseInterval {
  double start = 0.0;
  double end = 0.0;
};

struct GaitCycle {
  int start_frame = 0;    // a left heel strike
  int end_frame = 0;      // the next left heel strike (the cycle covers [start, end])
  double duration = 0.0;  // [s]
  double v = 0.0;         // [m/s] mean forward speed of the root on the floor
  double omega = 0.0;     // [rad/s] mean heading rate, positive turning left (+Z)
  // Each foot's stance in the cycle's phase; phase 0 is the left heel strike.
  // Meaningful when `steady` (both feet then have exactly one toe-off inside).
  PhaseInterval left_stance, right_stance;
  int right_strike_frame = -1;      // the right heel strike in between, -1 when none
  double right_strike_phase = 0.5;  // its phase
  // Every complete left-to-left cycle is listed; those that are not steady
  // walking (a start, a stop, a pause, a missing or extra step, a cycle that
  // reaches the clip's first or last frames where the filters are truncated)
  // have steady = false and the reason in `issue`. Only steady cycles belong
  // in a velocity space.
  bool steady = true;
  std::string issue;
};

// Resting heights of a foot's points [m, world z]; toe is NaN without a toe joint.
struct FootRest {
  double ankle = 0.0;
  double toe = 0.0;
};

struct GaitAnalysis {
  std::vector<unsigned char> left_contact, right_contact;  // per frame, 1 = planted
  std::vector<int> left_strikes, right_strikes;            // heel-strike frames, ascending
  std::vector<GaitCycle> cycles;                           // ascending start_frame
  // Per frame, the root on the floor [m, world] and heading [rad] (pelvis
  // forward = (left hip - right hip) x up, projected on the floor), unwrapped
  // so that differences are turn angles.
  std::vector<core::Vec2> root_xy;
  std::vector<double> heading;
  FootRest left_rest, right_rest;
  double floor_height = 0.0;  // [m, world z] lowest resting height of a foot point

  int steady_count() const;
};

// kBadInput when the clip is unusable or the roles lack the pelvis, a hip or
// an ankle. A clip too short for a cycle gives contacts and no cycles.
core::Result<GaitAnalysis> analyse_gait(const Clip& clip, const JointRoles& roles,
                                        const GaitSettings& settings = {});

}  // namespace eugene::mocap
