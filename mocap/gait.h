#pragma once
// Gait analysis (DESIGN §4, §5): foot contacts per frame, heel strikes, and
// gait cycles cut at the left heel strike, each with its average velocity
// (v, ω) and the feet's contact intervals in normalised phase — the points of
// the velocity space and the sync markers that blending needs.

#include <vector>

#include "core/error.h"
#include "mocap/roles.h"
#include "mocap/skeleton.h"

namespace eugene::mocap {

struct GaitSettings {
  // A foot is in contact when its lowest point (ankle or toe joint) is within
  // contact_height of its resting height and moves slower than contact_speed
  // (DESIGN §5 thresholds).
  double contact_height = 0.03;  // [m]
  double contact_speed = 0.15;   // [m/s], horizontal
  int median_window = 5;         // [frames], odd; removes one- and two-frame flicker
  double min_cycle_duration = 0.5;  // [s] shorter cycles are noise, not steps
  double max_cycle_duration = 2.5;  // [s] longer ones are pauses
};

// An interval of normalised phase [0, 1); end < start means it wraps past 1.
struct PhaseInterval {
  double start = 0.0;
  double end = 0.0;
};

struct GaitCycle {
  int start_frame = 0;   // a left heel strike
  int end_frame = 0;     // the next left heel strike (the cycle covers [start, end])
  double duration = 0.0; // [s]
  double v = 0.0;        // [m/s] mean forward speed of the root on the floor
  double omega = 0.0;    // [rad/s] mean heading rate, positive turning left (+Z)
  // Each foot's stance in the cycle's phase; phase 0 is the left heel strike.
  PhaseInterval left_stance, right_stance;
  double right_strike_phase = 0.5;  // phase of the right heel strike in between
};

struct GaitAnalysis {
  std::vector<unsigned char> left_contact, right_contact;  // per frame, 1 = planted
  std::vector<int> left_strikes, right_strikes;            // heel-strike frames
  std::vector<GaitCycle> cycles;
  // Per frame, the root on the floor [m, world] and heading [rad] (pelvis
  // forward = left-hip-to-right-hip normal, projected on the floor).
  std::vector<core::Vec2> root_xy;
  std::vector<double> heading;
};

core::Result<GaitAnalysis> analyse_gait(const Clip& clip, const JointRoles& roles,
                                        const GaitSettings& settings = {});

}  // namespace eugene::mocap
