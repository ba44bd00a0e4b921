#include "locomotion/locomotion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "locomotion/blend.h"

namespace eugene::locomotion {
namespace {

// Weights below this share are dropped after filtering: the blend changes by
// less than a hundredth of a degree, and fewer cycles are blended per frame.
constexpr double kMinWeight = 1e-4;

// Foot locking plans, lowers the pelvis where legs fall short and plans
// again; the pins shift a little each time, so a few rounds settle it.
constexpr int kLoweringPasses = 3;

// Sparse per-frame weights: frame f's are entries [begin[f], begin[f + 1]).
struct WeightTrack {
  std::vector<int> begin;
  std::vector<CycleWeight> entries;
  std::span<const CycleWeight> at(int f) const {
    return {entries.data() + begin[f], static_cast<std::size_t>(begin[f + 1] - begin[f])};
  }
};

struct QueryTrack {
  WeightTrack weights;
  int outside = 0, clamped = 0;
  int uncovered = 0;
  Interval uncovered_speed{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  double uncovered_max_abs_omega = 0.0;
};

// [m/s²] slower changes of speed are a walk held at that speed, not a ramp.
constexpr double kRampAcceleration = 0.05;

// Whether frame f, outside the hull, is one the controller covers by design:
// standing, or a start or stop ramp below the slowest cycle.
bool covered_by_design(const Trajectory& trajectory, int f, double slowest, double rest_speed) {
  const TrajectorySample& s = trajectory.samples[f];
  if (s.v >= slowest) return false;
  if (s.v < rest_speed) return true;
  const int last = trajectory.frame_count() - 1;
  const int a = std::max(0, f - 1), b = std::min(last, f + 1);
  if (b == a) return false;
  const double acceleration = (trajectory.samples[b].v - trajectory.samples[a].v) * trajectory.fps / (b - a);
  return std::abs(acceleration) >= kRampAcceleration;
}

core::Result<QueryTrack> query_weights(const Trajectory& trajectory, const MotionLibrary& library,
                                       double smoothing_s, double rest_speed) {
  const int frames = trajectory.frame_count();
  const int cycles = static_cast<int>(library.cycles().size());
  QueryTrack track;
  std::vector<std::array<CycleWeight, 3>> raw(static_cast<std::size_t>(frames));
  for (int f = 0; f < frames; ++f) {
    const TrajectorySample& s = trajectory.samples[f];
    auto q = library.velocity_space().query(s.v, s.omega);
    if (!q) return std::unexpected(q.error());
    for (int i = 0; i < 3; ++i) raw[f][i] = {q->ids[i], q->weights[i]};
    track.outside += q->inside ? 0 : 1;
    track.clamped += q->play_rate_clamped ? 1 : 0;
    if (!q->inside && !covered_by_design(trajectory, f, library.hull().speed_range().lo, rest_speed)) {
      ++track.uncovered;
      track.uncovered_speed.lo = std::min(track.uncovered_speed.lo, s.v);
      track.uncovered_speed.hi = std::max(track.uncovered_speed.hi, s.v);
      track.uncovered_max_abs_omega = std::max(track.uncovered_max_abs_omega, std::abs(s.omega));
    }
  }
  // Zero-phase Gaussian low-pass over time, renormalised at the ends.
  const double sigma = smoothing_s * trajectory.fps;
  const int radius = sigma > 1e-3 ? static_cast<int>(std::ceil(3.0 * sigma)) : 0;
  std::vector<double> kernel(static_cast<std::size_t>(radius + 1), 1.0);
  for (int d = 1; d <= radius; ++d) kernel[d] = std::exp(-0.5 * d * d / (sigma * sigma));
  std::vector<double> dense(static_cast<std::size_t>(frames) * cycles, 0.0);
  std::vector<double> norm(static_cast<std::size_t>(frames), 0.0);
  for (int g = 0; g < frames; ++g) {
    for (int f = std::max(0, g - radius); f <= std::min(frames - 1, g + radius); ++f) {
      const double k = kernel[std::abs(f - g)];
      norm[f] += k;
      for (const CycleWeight& w : raw[g])
        dense[static_cast<std::size_t>(f) * cycles + w.cycle] += k * w.weight;
    }
  }
  track.weights.begin.reserve(static_cast<std::size_t>(frames) + 1);
  for (int f = 0; f < frames; ++f) {
    track.weights.begin.push_back(static_cast<int>(track.weights.entries.size()));
    double kept = 0.0;
    const std::size_t first = track.weights.entries.size();
    for (int c = 0; c < cycles; ++c) {
      const double w = dense[static_cast<std::size_t>(f) * cycles + c] / norm[f];
      if (w < kMinWeight) continue;
      track.weights.entries.push_back({c, w});
      kept += w;
    }
    for (std::size_t i = first; i < track.weights.entries.size(); ++i)
      track.weights.entries[i].weight /= kept;
  }
  track.weights.begin.push_back(static_cast<int>(track.weights.entries.size()));
  return track;
}

core::Quat yaw(double angle) { return core::Quat(Eigen::AngleAxisd(angle, core::Vec3::UnitZ())); }

// Normalised lerp from a toward b (signs aligned): the standing blend, whose
// poses are close enough that slerp's constant speed buys nothing.
core::Quat nlerp(const core::Quat& a, const core::Quat& b, double t) {
  const double sign = a.dot(b) < 0.0 ? -1.0 : 1.0;
  core::Quat q;
  q.coeffs() = (1.0 - t) * a.coeffs() + (sign * t) * b.coeffs();
  q.normalize();
  return q;
}

}  // namespace

std::string hull_coverage_warning(const LocomotionReport& report) {
  if (report.frames == 0 || report.uncovered_frames <= kUncoveredShareWarning * report.frames) return {};
  char text[320];
  std::snprintf(
      text, sizeof text,
      "%d of %d frames (%.0f %%) ask for speeds the motion library does not cover: v %.2f..%.2f m/s, "
      "|omega| up to %.2f rad/s asked; the library covers v %.2f..%.2f m/s, |omega| up to %.2f rad/s",
      report.uncovered_frames, report.frames, 100.0 * report.uncovered_frames / report.frames,
      report.uncovered_speed.lo, report.uncovered_speed.hi, report.uncovered_max_abs_omega,
      report.library_speed.lo, report.library_speed.hi, report.library_max_abs_omega);
  return text;
}

core::Result<LocomotionResult> animate_locomotion(const Trajectory& trajectory, const MotionLibrary& library,
                                                  const LocomotionSettings& settings) {
  if (std::string reason = validate(trajectory, settings.max_speed, settings.max_turn_rate);
      !reason.empty()) {
    return core::fail(core::ErrorCode::kBadInput, "trajectory: " + reason);
  }
  if (!(settings.rest_speed > 0.0) || !(settings.weight_smoothing >= 0.0)) {
    return core::fail(core::ErrorCode::kBadInput,
                      "locomotion settings: rest_speed must be > 0, weight_smoothing >= 0");
  }
  auto queried = query_weights(trajectory, library, settings.weight_smoothing, settings.rest_speed);
  if (!queried) return std::unexpected(queried.error());
  const WeightTrack& weights = queried->weights;

  const mocap::Skeleton& skeleton = library.skeleton();
  const mocap::JointRoles& roles = library.roles();
  const int joints = skeleton.size();
  const int frames = trajectory.frame_count();
  const double dt = 1.0 / trajectory.fps;

  LocomotionResult result;
  LocomotionReport& report = result.report;
  report.frames = frames;
  report.outside_hull_frames = queried->outside;
  report.play_rate_clamped_frames = queried->clamped;
  report.uncovered_frames = queried->uncovered;
  if (queried->uncovered > 0) report.uncovered_speed = queried->uncovered_speed;
  report.uncovered_max_abs_omega = queried->uncovered_max_abs_omega;
  report.library_speed = library.hull().speed_range();
  for (const core::Vec2& vertex : library.hull().vertices())
    report.library_max_abs_omega = std::max(report.library_max_abs_omega, std::abs(vertex.y()));
  result.clip.name = "locomotion";
  result.clip.skeleton = skeleton;
  result.clip.fps = trajectory.fps;
  result.clip.frames.assign(static_cast<std::size_t>(frames), rest_pose(skeleton));
  result.left_contact.assign(static_cast<std::size_t>(frames), 0);
  result.right_contact.assign(static_cast<std::size_t>(frames), 0);
  for (auto* flags : {&result.left_heel, &result.left_toe, &result.right_heel, &result.right_toe}) {
    flags->assign(static_cast<std::size_t>(frames), 0);
  }
  result.phase.resize(static_cast<std::size_t>(frames));

  const PelvisAncestry& ancestry = library.pelvis_ancestry();

  BlendedSample blend;
  blend.resize(joints);
  const std::vector<core::Quat>& standing = library.standing_rotations();
  double phase = settings.start_phase - std::floor(settings.start_phase);
  // Planted joints by the blended cycles' contact vote, or standing still
  // by the standing pose's contacts.
  std::vector<FootPlant> plants(static_cast<std::size_t>(frames));
  std::vector<double> walking(static_cast<std::size_t>(frames));          // 1 - the standing blend's share
  std::vector<unsigned char> still(static_cast<std::size_t>(frames), 0);  // standing still

  for (int f = 0; f < frames; ++f) {
    const TrajectorySample& s = trajectory.samples[f];
    const auto w = weights.at(f);
    result.phase[f] = phase;
    blend_cycles(library, w, phase, blend);

    // Below the slowest cadence the velocity space allows (min_play_rate ×
    // the blended cycle's), steps shorten instead: the pose blends toward
    // standing by the share that makes the remaining stride match the speed
    // at that cadence. Below rest_speed it goes on to standing still.
    const double stride = blended_stride(library, w);
    const double period = blended_period(library, w);
    const double slowest = library.velocity_space().settings().min_play_rate * stride / period;  // [m/s]
    const double shortened = slowest > 0.0 ? std::clamp(1.0 - s.v / slowest, 0.0, 1.0) : 0.0;
    const double standing_share = 1.0 - core::smoothstep(s.v / settings.rest_speed);
    const double rest = std::max(standing_share, shortened);
    walking[f] = 1.0 - rest;
    mocap::Pose& pose = result.clip.frames[f];
    for (int j = 0; j < joints; ++j) {
      pose.rotations[j] = rest > 0.0 ? nlerp(blend.rotations[j], standing[j], rest) : blend.rotations[j];
      pose.translations[j] = blend.translations[j];
    }

    // Pelvis on the trajectory, plus the in-cycle offsets from the mean path.
    const core::Vec3 offset = (1.0 - rest) * blend.pelvis_offset + rest * library.standing_pelvis_offset();
    const core::Quat heading = yaw(s.heading);
    const core::Vec3 planar(settings.forward_surge * offset.x(), settings.sway_scale * offset.y(), 0.0);
    const core::Vec3 pelvis_position =
        core::Vec3(s.position.x(), s.position.y(), offset.z()) + heading * planar;
    ancestry.place(pose, roles.pelvis, heading * pose.rotations[roles.pelvis], pelvis_position);

    // Standing still, a joint is planted when it is down in the standing
    // pose: the trailing heel of a double support stays up.
    FootPlant& plant = plants[f];
    const bool standing_still = standing_share > 0.5;
    const unsigned char standing_bits = library.standing_contacts();
    const unsigned char heel_bit[2] = {kLeftHeel, kRightHeel};
    const unsigned char toe_bit[2] = {kLeftToe, kRightToe};
    for (int foot = 0; foot < 2; ++foot) {
      plant.heel[foot] =
          standing_still ? (standing_bits & heel_bit[foot]) != 0 : blend.contact_vote[2 * foot] >= 0.5;
      plant.toe[foot] =
          standing_still ? (standing_bits & toe_bit[foot]) != 0 : blend.contact_vote[2 * foot + 1] >= 0.5;
      // A foot with neither joint down in the standing pose still rests on the floor.
      if (standing_still && !plant.heel[foot] && !plant.toe[foot]) plant.toe[foot] = true;
    }
    report.rest_frames += standing_still ? 1 : 0;
    still[f] = standing_still;

    // Distance matching: the planted foot moves back one (shortened) stride
    // per cycle.
    const double step_length = stride * (1.0 - rest);  // [m] per cycle
    const double speed = f + 1 < frames ? 0.5 * (s.v + trajectory.samples[f + 1].v) : s.v;
    if (step_length > 1e-6 && !standing_still) {
      const double rate = s.v / step_length * period;
      report.min_play_rate = std::min(report.min_play_rate, rate);
      report.max_play_rate = std::max(report.max_play_rate, rate);
      phase += speed * dt / step_length;
      phase -= std::floor(phase);
    }
  }
  // The DESIGN §5 contacts of the blended motion (low and slow joints) are
  // planted too, both frames of each pair, so that locking holds every foot
  // joint the skate figure measures.
  result.design_contacts = detect_contacts(result.clip, roles);

  if (settings.foot_locking) {
    const JointContacts& design = result.design_contacts;
    const auto design_pair = [frames](const ContactFlags& flags, int f) {
      return !flags.empty() && (flags[f] || (f + 1 < frames && flags[f + 1]));
    };
    for (int f = 0; f < frames; ++f) {
      FootPlant& plant = plants[f];
      plant.heel[0] = plant.heel[0] || design_pair(design.left_heel, f);
      plant.toe[0] = plant.toe[0] || design_pair(design.left_toe, f);
      plant.heel[1] = plant.heel[1] || design_pair(design.right_heel, f);
      plant.toe[1] = plant.toe[1] || design_pair(design.right_toe, f);
    }
    std::vector<WorldPose> blended(static_cast<std::size_t>(frames));
    for (int f = 0; f < frames; ++f) world_pose(skeleton, result.clip.frames[f], blended[f]);
    FootLocker locker(library, trajectory.fps);
    std::vector<double> lowered(static_cast<std::size_t>(frames), 0.0);  // [m] pelvis
    locker.plan(blended, plants, lowered);
    result.settling_steps = settling_steps(still, blended, locker, roles, trajectory);
    lift_for_steps(result.settling_steps, plants, result.design_contacts);
    for (int pass = 0; pass < kLoweringPasses; ++pass) {
      locker.plan(blended, plants, lowered);
      const std::vector<double> lowering = locker.pelvis_lowering();
      bool changed = false;
      for (int f = 0; f < frames; ++f) {
        // Standing, the legs keep the standing pose's length.
        const double more = walking[f] * (lowering[f] - lowered[f]);
        if (more <= 1e-6) continue;
        changed = true;
        lowered[f] += more;
        core::Vec3& pelvis = result.clip.frames[f].translations[roles.pelvis];
        pelvis = ancestry.above.inverse() * (ancestry.above * pelvis - more * core::Vec3::UnitZ());
        world_pose(skeleton, result.clip.frames[f], blended[f]);
      }
      if (!changed) break;
    }
    locker.plan(blended, plants, lowered);
    for (int f = 0; f < frames; ++f) {
      locker.apply(f, blended[f], result.clip.frames[f], report.foot_lock);
      result.left_heel[f] = locker.target(f, 0).heel_pinned;
      result.left_toe[f] = locker.target(f, 0).toe_pinned;
      result.right_heel[f] = locker.target(f, 1).heel_pinned;
      result.right_toe[f] = locker.target(f, 1).toe_pinned;
    }
  } else {
    for (int f = 0; f < frames; ++f) {
      result.left_heel[f] = plants[f].heel[0];
      result.left_toe[f] = plants[f].toe[0];
      result.right_heel[f] = plants[f].heel[1];
      result.right_toe[f] = plants[f].toe[1];
    }
  }
  for (int f = 0; f < frames; ++f) {
    result.left_contact[f] = result.left_heel[f] || result.left_toe[f];
    result.right_contact[f] = result.right_heel[f] || result.right_toe[f];
  }

  for (int f = 1; f < frames; ++f) {
    const mocap::Pose& previous = result.clip.frames[f - 1];
    const mocap::Pose& pose = result.clip.frames[f];
    for (int j = 0; j < joints; ++j) {
      const double step = core::rotation_angle_between(previous.rotations[j], pose.rotations[j]);
      if (step > report.max_joint_step_rad) {
        report.max_joint_step_rad = step;
        report.max_joint_step_frame = f;
        report.max_joint_step_joint = j;
      }
    }
  }
  return result;
}

core::Result<mocap::Pose> standing_skeleton_pose(const MotionLibrary& library, double fps) {
  Trajectory still;
  still.fps = fps;
  still.samples.resize(2);
  auto standing = animate_locomotion(still, library);
  if (!standing) return std::unexpected(standing.error());
  return standing->clip.frames.front();
}

}  // namespace eugene::locomotion
