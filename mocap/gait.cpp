#include "mocap/gait.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace eugene::mocap {

namespace {

using core::Vec2;

struct FootPoints {
  std::vector<Vec3> ankle, toe;  // [m, world] per frame; toe empty without a toe joint
};

// Half span in frames for a time span, at least one frame.
int half_frames(double span, double fps) {
  return std::max(1, static_cast<int>(std::lround(span * fps / 2.0)));
}

double percentile(std::vector<double> values, double fraction) {
  const auto k =
      static_cast<std::size_t>(std::clamp(fraction, 0.0, 1.0) * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<long>(k), values.end());
  return values[k];
}

// Contact of one point per frame: it lands when near its resting height and
// slow, and is released only beyond release_factor times those limits.
std::vector<unsigned char> point_contact(const std::vector<Vec3>& track, double rest, double fps, int half,
                                         const GaitSettings& settings) {
  const int n = static_cast<int>(track.size());
  std::vector<unsigned char> contact(track.size(), 0);
  bool planted = false;
  for (int f = 0; f < n; ++f) {
    const int f0 = std::max(0, f - half), f1 = std::min(n - 1, f + half);
    const double speed = f1 > f0 ? (track[f1] - track[f0]).head<2>().norm() * fps / (f1 - f0) : 0.0;
    const double height = track[f].z() - rest;
    const double scale = planted ? settings.release_factor : 1.0;
    planted = height < scale * settings.contact_height && speed < scale * settings.contact_speed;
    contact[f] = planted;
  }
  return contact;
}

// Majority over a symmetric window, shrunk at the clip's ends so it stays odd.
std::vector<unsigned char> median_filter(const std::vector<unsigned char>& in, int half) {
  const int n = static_cast<int>(in.size());
  std::vector<unsigned char> out(in.size(), 0);
  for (int f = 0; f < n; ++f) {
    const int h = std::min({half, f, n - 1 - f});
    int on = 0;
    for (int g = f - h; g <= f + h; ++g) on += in[g];
    out[f] = 2 * on > 2 * h + 1;
  }
  return out;
}

std::vector<unsigned char> foot_contact(const FootPoints& foot, double fps, int speed_half,
                                        const GaitSettings& settings, FootRest& rest) {
  auto heights = [](const std::vector<Vec3>& track) {
    std::vector<double> z(track.size());
    for (std::size_t f = 0; f < track.size(); ++f) z[f] = track[f].z();
    return z;
  };
  rest.ankle = percentile(heights(foot.ankle), settings.rest_percentile);
  rest.toe = std::numeric_limits<double>::quiet_NaN();
  std::vector<unsigned char> contact = point_contact(foot.ankle, rest.ankle, fps, speed_half, settings);
  if (!foot.toe.empty()) {
    rest.toe = percentile(heights(foot.toe), settings.rest_percentile);
    const auto toe = point_contact(foot.toe, rest.toe, fps, speed_half, settings);
    for (std::size_t f = 0; f < contact.size(); ++f) contact[f] |= toe[f];
  }
  return contact;
}

// Frames where the signal switches to `to` (the first frame of the new state).
std::vector<int> transitions(const std::vector<unsigned char>& signal, unsigned char to) {
  std::vector<int> frames;
  for (std::size_t f = 1; f < signal.size(); ++f) {
    if (signal[f] == to && signal[f - 1] != to) frames.push_back(static_cast<int>(f));
  }
  return frames;
}

std::vector<int> inside(const std::vector<int>& frames, int after, int before) {
  std::vector<int> result;
  for (int f : frames) {
    if (f > after && f < before) result.push_back(f);
  }
  return result;
}

// Root displacement along the heading over [a, b] [m].
double forward_distance(const GaitAnalysis& gait, int a, int b) {
  double distance = 0.0;
  for (int f = a; f < b; ++f) {
    const double mid = 0.5 * (gait.heading[f] + gait.heading[f + 1]);
    distance += (gait.root_xy[f + 1] - gait.root_xy[f]).dot(Vec2(std::cos(mid), std::sin(mid)));
  }
  return distance;
}

std::string format(const char* pattern, double value) {
  char text[96];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

// Mean forward speed of the root over one step (half a cycle of `frames`)
// centred on frame `at`, shrunk at the clip's ends [m/s].
double speed_around(const GaitAnalysis& gait, int at, int frames, double fps) {
  const int last = static_cast<int>(gait.heading.size()) - 1;
  const int a = std::max(0, at - frames / 4), b = std::min(last, at + frames / 4);
  return b > a ? forward_distance(gait, a, b) * fps / (b - a) : 0.0;
}

// The first frame of `frames` after `after`, -1 when none.
int first_after(const std::vector<int>& frames, int after) {
  const auto it = std::upper_bound(frames.begin(), frames.end(), after);
  return it == frames.end() ? -1 : *it;
}

// The first reason the cycle is not steady walking, empty when it is.
// Speeds are compared at the cycle's two ends, where periodic walking is at
// the same phase. Only a large ratio marks a start or a stop: walkers slow
// down by a third into a sharp turn and those cycles are wanted.
std::string cycle_issue(const GaitAnalysis& gait, const GaitCycle& cycle, int right_strikes, bool right_lifts,
                        int edge_margin, double fps, const GaitSettings& settings) {
  const int last = static_cast<int>(gait.heading.size()) - 1;
  const int a = cycle.start_frame, b = cycle.end_frame;
  if (a < edge_margin) return "touches the clip's start";
  if (b > last - edge_margin) return "touches the clip's end";
  if (cycle.duration < settings.min_cycle_duration)
    return format("shorter than %.2f s", settings.min_cycle_duration);
  if (cycle.duration > settings.max_cycle_duration)
    return format("longer than %.2f s", settings.max_cycle_duration);
  if (right_strikes != 1) return std::to_string(right_strikes) + " right heel strikes";
  if (!right_lifts) return "right stance runs past the clip's end";
  int run = 0, longest = 0;
  for (int f = a; f <= b; ++f) {
    run = gait.left_contact[f] && gait.right_contact[f] ? run + 1 : 0;
    longest = std::max(longest, run);
  }
  if (longest / fps > settings.max_double_support)
    return format("pause: both feet planted %.2f s", longest / fps);
  const double at_start = speed_around(gait, a, b - a, fps), at_end = speed_around(gait, b, b - a, fps);
  // The planner steers forward walking only; a ratio of speeds not both
  // forward means nothing.
  if (at_start <= 0.0 || at_end <= 0.0) {
    char text[128];
    std::snprintf(text, sizeof text, "does not walk forward (%.2f m/s at its start, %.2f at its end)",
                  at_start, at_end);
    return text;
  }
  const double ratio = std::min(at_start, at_end) / std::max({at_start, at_end, 1e-9});
  if (ratio < settings.min_end_speed_ratio) {
    return format(at_end > at_start ? "starts slow (%.0f %% of the end speed)"
                                    : "ends slow (%.0f %% of the start speed)",
                  100.0 * ratio);
  }
  return {};
}

std::string validate_roles(const Skeleton& skeleton, const JointRoles& roles) {
  auto valid = [&](int joint) { return joint >= 0 && joint < skeleton.size(); };
  auto optional_valid = [&](int joint) { return joint == -1 || valid(joint); };
  if (!valid(roles.pelvis)) return "no pelvis joint";
  for (const LegRoles* leg : {&roles.left_leg, &roles.right_leg}) {
    if (!valid(leg->hip) || !valid(leg->ankle)) return "no hip or ankle joint";
    if (!optional_valid(leg->toe)) return "toe joint out of range";
  }
  return {};
}

}  // namespace

int GaitAnalysis::steady_count() const {
  return static_cast<int>(
      std::count_if(cycles.begin(), cycles.end(), [](const GaitCycle& c) { return c.steady; }));
}

core::Result<GaitAnalysis> analyse_gait(const Clip& clip, const JointRoles& roles,
                                        const GaitSettings& settings) {
  if (std::string reason = clip.validate(); !reason.empty()) return core::bad_input(clip.name, 0, reason);
  if (std::string reason = validate_roles(clip.skeleton, roles); !reason.empty()) {
    return core::bad_input(clip.name, 0, "gait analysis: " + reason);
  }
  const int n = clip.frame_count();
  const double fps = clip.fps;
  GaitAnalysis gait;
  gait.root_xy.resize(clip.frames.size());
  gait.heading.resize(clip.frames.size());
  FootPoints left, right;
  std::vector<Vec3> positions;
  for (int f = 0; f < n; ++f) {
    joint_positions(clip.skeleton, clip.frames[f], positions);
    gait.root_xy[f] = positions[roles.pelvis].head<2>();
    const Vec3 across = positions[roles.left_leg.hip] - positions[roles.right_leg.hip];
    const Vec3 forward = across.cross(Vec3::UnitZ());
    const double heading = std::atan2(forward.y(), forward.x());
    gait.heading[f] =
        f == 0 ? heading : gait.heading[f - 1] + core::wrap_angle(heading - gait.heading[f - 1]);
    left.ankle.push_back(positions[roles.left_leg.ankle]);
    right.ankle.push_back(positions[roles.right_leg.ankle]);
    if (roles.left_leg.toe >= 0) left.toe.push_back(positions[roles.left_leg.toe]);
    if (roles.right_leg.toe >= 0) right.toe.push_back(positions[roles.right_leg.toe]);
  }

  const int speed_half = half_frames(settings.speed_span, fps);
  const int median_half = half_frames(settings.median_window, fps);
  gait.left_contact =
      median_filter(foot_contact(left, fps, speed_half, settings, gait.left_rest), median_half);
  gait.right_contact =
      median_filter(foot_contact(right, fps, speed_half, settings, gait.right_rest), median_half);
  // fmin skips the NaN of a missing toe.
  gait.floor_height = std::fmin(std::fmin(gait.left_rest.ankle, gait.left_rest.toe),
                                std::fmin(gait.right_rest.ankle, gait.right_rest.toe));
  gait.left_strikes = transitions(gait.left_contact, 1);
  gait.right_strikes = transitions(gait.right_contact, 1);
  const std::vector<int> left_offs = transitions(gait.left_contact, 0);
  const std::vector<int> right_offs = transitions(gait.right_contact, 0);

  // Filters near the ends see truncated windows, so events there are unsure.
  const int edge_margin = speed_half + median_half;
  for (std::size_t i = 0; i + 1 < gait.left_strikes.size(); ++i) {
    GaitCycle cycle;
    cycle.start_frame = gait.left_strikes[i];
    cycle.end_frame = gait.left_strikes[i + 1];
    const int a = cycle.start_frame, b = cycle.end_frame;
    const double frames = b - a;
    cycle.duration = frames / fps;
    cycle.v = forward_distance(gait, a, b) / cycle.duration;
    cycle.omega = (gait.heading[b] - gait.heading[a]) / cycle.duration;
    const auto rights = inside(gait.right_strikes, a, b);
    bool right_lifts = false;
    // Toe-offs follow their own strike: a one-frame gap without contact
    // around the other foot's strike must not lose a stance.
    cycle.left_stance = {0.0, (first_after(left_offs, a) - a) / frames};
    if (!rights.empty()) {
      const int r = rights.front();
      cycle.right_strike_frame = r;
      cycle.right_strike_phase = (r - a) / frames;
      const int off = first_after(right_offs, r);
      // Past the cycle's end the stance wraps to the next cycle's phase.
      right_lifts = off >= 0;
      if (right_lifts) cycle.right_stance = {cycle.right_strike_phase, std::fmod((off - a) / frames, 1.0)};
    }
    cycle.issue =
        cycle_issue(gait, cycle, static_cast<int>(rights.size()), right_lifts, edge_margin, fps, settings);
    cycle.steady = cycle.issue.empty();
    gait.cycles.push_back(std::move(cycle));
  }
  return gait;
}

}  // namespace eugene::mocap
