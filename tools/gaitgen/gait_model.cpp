#include "tools/gaitgen/gait_model.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "tools/gaitgen/gait_curves.h"

namespace eugene::gaitgen {

using core::kPi;
using mocap::Quat;
using mocap::Vec3;

namespace {

constexpr int kLeft = 0, kRight = 1;
constexpr double kDeg = kPi / 180.0;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kDoubleSupport = kStanceFraction - 0.5;  // of the cycle, after each strike
constexpr double kToeOut = 5.0 * kDeg;                    // foot progression angle, a typical adult value
constexpr double kMaxToeExtension = 70.0 * kDeg;
constexpr double kArmAbduction = 8.0 * kDeg;  // arms hang just clear of the thighs
constexpr double kMinKnee = 2.0 * kDeg;       // stance knee never locks straight
constexpr double kKneeKept = 0.70;            // of the curve's knee flexion, at least
constexpr double kLoweringSpread = 0.15;      // [s] half-width of a root lowering
// Minimum toe clearance in mid-swing, about the measured 1-2 cm (Winter 1992,
// "Foot trajectory in human gait", Phys. Ther. 72:45-53).
constexpr double kSwingClearance = 0.015;  // [m]

Quat axis_angle(double angle, const Vec3& axis) { return Quat(Eigen::AngleAxisd(angle, axis)); }
Quat rot_x(double a) { return axis_angle(a, Vec3::UnitX()); }
Quat rot_y(double a) { return axis_angle(a, Vec3::UnitY()); }
Quat rot_z(double a) { return axis_angle(a, Vec3::UnitZ()); }

double frac(double x) { return x - std::floor(x); }
double pitch_of(const Quat& foot) { return std::asin(std::clamp((foot * Vec3::UnitX()).z(), -1.0, 1.0)); }
double yaw_of(const Quat& q) {
  const Vec3 forward = q * Vec3::UnitX();
  return std::atan2(forward.y(), forward.x());
}

// Everything about one leg in one frame; positions with the root at the origin
// unless named _w (world).
struct LegFrame {
  double phase = 0.0;  // the leg's own gait phase, 0 = its heel strike
  bool stance = false;
  Vec3 hip = Vec3::Zero();             // hip joint
  Vec3 ankle = Vec3::Zero();           // ankle joint as the curves put it
  Quat pelvis_hip = Quat::Identity();  // hip local rotation from the curves
  Quat foot_curve = Quat::Identity();  // foot world orientation from the curves
  double yaw_fix = 0.0;                // [rad] about Z, applied to the foot (stance: fixed yaw)
  double pitch_fix = 0.0;              // [rad] toe-up correction of the stance foot (foot flat)
  double toe_extension = 0.0;          // [rad] toe joint dorsiflexion
  Vec3 offset = Vec3::Zero();          // IK offset of the ankle [m, world]
  Quat foot() const { return rot_z(yaw_fix) * foot_curve * rot_y(-pitch_fix); }
};

struct Frame {
  double time = 0.0;  // [s] from the clip's first frame
  double heading = 0.0;
  Vec3 root = Vec3::Zero();  // [m, world]
  Quat pelvis = Quat::Identity();
  std::array<LegFrame, 2> legs;
  std::array<Quat, 21> upper;  // local rotations, indexed by joint, legs unused
};

class WalkModel {
 public:
  WalkModel(const WalkSpec& spec, const MannequinDims& dims, double hip_scale)
      : spec_(spec),
        dims_(dims),
        skeleton_(mannequin_skeleton(dims)),
        timing_(gait_timing(spec.speed)),
        hip_scale_(hip_scale) {}

  // Frames from -warmup to the clip's end; the first `warmup_frames()` are
  // dropped from the clip (they settle the pins).
  std::vector<Frame> simulate() const;
  int warmup_frames() const { return static_cast<int>(std::lround(2.0 * timing_.cycle_period * spec_.fps)); }
  mocap::Clip to_clip(const std::vector<Frame>& frames) const;
  // Mean speed of the root along its heading over whole cycles [m/s].
  double measured_speed(const std::vector<Frame>& frames) const;

 private:
  void pose_curves(Frame& frame) const;
  Vec3 pivot(const LegFrame& leg, bool ball) const;  // relative to the ankle [m, world]
  bool ball_is_lower(const LegFrame& leg) const { return pivot(leg, true).z() < pivot(leg, false).z(); }
  double lowest_point(const LegFrame& leg) const;  // of heel, ball and toe tip, below the ankle [m]
  void solve_leg(const Frame& frame, int side, mocap::Pose& pose) const;

  WalkSpec spec_;
  MannequinDims dims_;
  mocap::Skeleton skeleton_;
  GaitTiming timing_;
  double hip_scale_;
};

int joint(const mocap::Skeleton& s, const char* name) { return s.find(name); }

void WalkModel::pose_curves(Frame& frame) const {
  const NormativeCurves& curves = normative_curves();
  const double phase_left = frac(0.3 + frame.time / timing_.cycle_period);
  const double stride_ratio = timing_.stride_length / 1.25;  // 1.25 m: stride at 1 m/s (approx.)
  const double tau = kTwoPi * phase_left;
  // Pelvis after Kadaba et al. 1990: rotation brings the striking side forward
  // (+-4 deg, growing with stride), obliquity lifts the stance side (+-4 deg,
  // peak at loading response), tilt oscillates twice a cycle (+-1.5 deg).
  const double rotation = -4.0 * kDeg * std::min(stride_ratio, 1.6) * std::cos(tau);
  const double obliquity = 4.0 * kDeg * std::cos(tau - kTwoPi * 0.15);
  const double tilt = 1.5 * kDeg * std::cos(2.0 * tau - kTwoPi * 0.9);
  frame.heading = spec_.turn_rate * frame.time;
  frame.pelvis = rot_z(frame.heading + rotation) * rot_x(obliquity) * rot_y(tilt);

  const mocap::Skeleton& s = skeleton_;
  frame.upper.fill(Quat::Identity());
  // The trunk stays upright and counter-rotates against the pelvis; the neck
  // and head keep the gaze along the heading.
  frame.upper[joint(s, "spine_lower")] = rot_x(-0.7 * obliquity) * rot_y(-tilt);
  frame.upper[joint(s, "spine_upper")] = rot_z(-1.6 * rotation);
  frame.upper[joint(s, "neck")] = rot_z(0.3 * rotation) * rot_x(-0.15 * obliquity);
  frame.upper[joint(s, "head")] = rot_z(0.3 * rotation) * rot_x(-0.15 * obliquity);
  // Arm swing after Murray, Sepic & Barnard 1967: each arm swings with the
  // opposite leg, shoulder and elbow excursions growing with speed.
  const double v = spec_.speed;
  for (int side : {kLeft, kRight}) {
    const double arm_tau = tau + (side == kLeft ? 0.0 : kPi);
    const double swing = -std::cos(arm_tau - kPi);  // +1 when this arm is forward
    const double flexion = (-4.0 + (4.0 + 8.0 * v) * swing) * kDeg;
    const double elbow = (18.0 + (2.0 + 8.0 * v) * swing) * kDeg;
    const double y = side == kLeft ? 1.0 : -1.0;
    const char* shoulder = side == kLeft ? "shoulder_l" : "shoulder_r";
    const char* elbow_joint = side == kLeft ? "elbow_l" : "elbow_r";
    frame.upper[joint(s, shoulder)] = rot_y(-flexion) * rot_x(-y * (kPi / 2 - kArmAbduction));
    frame.upper[joint(s, elbow_joint)] = axis_angle(elbow, Vec3(0, 0, -y));
  }

  for (int side : {kLeft, kRight}) {
    LegFrame& leg = frame.legs[side];
    leg.phase = side == kLeft ? phase_left : frac(phase_left + 0.5);
    leg.stance = leg.phase < kStanceFraction;
    const double hip_mean = curves.hip_flexion.a0;
    const double hip = hip_mean + hip_scale_ * (curves.hip_flexion(leg.phase) - hip_mean) - kMeanPelvicTilt;
    const double y = side == kLeft ? 1.0 : -1.0;
    leg.pelvis_hip = rot_y(-hip * kDeg) * rot_x(-y * curves.hip_adduction(leg.phase) * kDeg);
    const Quat knee = rot_y(curves.knee_flexion(leg.phase) * kDeg);
    const Quat ankle = rot_y(-curves.ankle_dorsiflexion(leg.phase) * kDeg);
    const Vec3 hip_offset(0, y * dims_.hip_half_width, dims_.hip_height - 0.560 * dims_.stature);
    leg.hip = frame.pelvis * hip_offset;
    const Quat thigh = frame.pelvis * leg.pelvis_hip;
    const Quat shank = thigh * knee;
    leg.ankle = leg.hip + thigh * Vec3(0, 0, -dims_.thigh) + shank * Vec3(0, 0, -dims_.shank);
    leg.foot_curve = shank * ankle;
    if (leg.stance) {
      // Stance foot yaw: the heading at mid-stance, toed out.
      const double mid_time = frame.time + (kStanceFraction / 2 - leg.phase) * timing_.cycle_period;
      const double target = spec_.turn_rate * mid_time + y * kToeOut;
      leg.yaw_fix = core::wrap_angle(target - yaw_of(leg.foot_curve));
      // Foot flat between loading response and heel-off: the curves' ankle is
      // corrected so the sole lies on the floor (the published segment angles
      // do not close the chain exactly).
      const double flat = leg.phase < 0.10 ? core::smoothstep(leg.phase / 0.10)
                                           : 1.0 - core::smoothstep((leg.phase - 0.40) / 0.12);
      leg.pitch_fix = -flat * pitch_of(rot_z(leg.yaw_fix) * leg.foot_curve);
      leg.toe_extension = std::clamp(-pitch_of(leg.foot()), 0.0, kMaxToeExtension);
    }
  }
}

Vec3 WalkModel::pivot(const LegFrame& leg, bool ball) const {
  const Quat foot = leg.foot();
  if (!ball) return foot * Vec3(-dims_.heel_back, 0, -dims_.ankle_height);
  const Vec3 toe_joint = foot * Vec3(dims_.ball_forward, 0, dims_.toe_height - dims_.ankle_height);
  return toe_joint + foot * rot_y(-leg.toe_extension) * Vec3(0, 0, -dims_.toe_height);
}

double WalkModel::lowest_point(const LegFrame& leg) const {
  const Quat foot = leg.foot();
  const Vec3 toe_joint = foot * Vec3(dims_.ball_forward, 0, dims_.toe_height - dims_.ankle_height);
  const Vec3 tip =
      toe_joint + foot * rot_y(-leg.toe_extension) * Vec3(dims_.toe_length, 0, -dims_.toe_height);
  return std::min({pivot(leg, false).z(), pivot(leg, true).z(), tip.z()});
}

std::vector<Frame> WalkModel::simulate() const {
  const int warmup = warmup_frames();
  const int count = warmup + static_cast<int>(std::lround(spec_.duration * spec_.fps)) + 1 + warmup;
  std::vector<Frame> frames(static_cast<std::size_t>(count));
  struct Pin {
    bool active = false;
    bool ball = false;
    Vec3 point = Vec3::Zero();  // [m, world] on the floor
  };
  std::array<Pin, 2> pins;
  std::vector<double> need(static_cast<std::size_t>(count), 0.0);  // [m] root lowering
  for (int i = 0; i < count; ++i) {
    Frame& frame = frames[i];
    frame.time = (i - warmup) / spec_.fps;
    pose_curves(frame);
    // Root placement demanded by each stance foot's pin.
    std::array<Vec3, 2> placement{Vec3::Zero(), Vec3::Zero()};
    std::array<bool, 2> placed{false, false};
    for (int side : {kLeft, kRight}) {
      const LegFrame& leg = frame.legs[side];
      Pin& pin = pins[side];
      if (!leg.stance) {
        pin.active = false;
        continue;
      }
      if (!pin.active) continue;
      placement[side] = pin.point - (leg.ankle + pivot(leg, pin.ball));
      const bool ball = ball_is_lower(leg);
      if (ball != pin.ball) {
        // The foot rolls onto its other contact point, which touches the floor now.
        pin.ball = ball;
        pin.point = placement[side] + leg.ankle + pivot(leg, ball);
        pin.point.z() = 0.0;
        placement[side] = pin.point - (leg.ankle + pivot(leg, ball));
      }
      placed[side] = true;
    }
    for (int side : {kLeft, kRight}) {
      const LegFrame& leg = frame.legs[side];
      Pin& pin = pins[side];
      if (!leg.stance || pin.active) continue;
      // Heel strike (or the first frame): the foot lands where the other
      // foot's placement of the root puts it.
      const int other = 1 - side;
      Vec3 reference = placed[other] ? placement[other] : Vec3::Zero();
      pin.active = true;
      pin.ball = ball_is_lower(leg);
      pin.point = reference + leg.ankle + pivot(leg, pin.ball);
      pin.point.z() = 0.0;
      placement[side] = pin.point - (leg.ankle + pivot(leg, pin.ball));
      placed[side] = true;
    }
    if (placed[kLeft] && placed[kRight]) {
      const int lead = frame.legs[kLeft].phase < frame.legs[kRight].phase ? kLeft : kRight;
      const double w = core::smoothstep(frame.legs[lead].phase / kDoubleSupport);
      frame.root = (1.0 - w) * placement[1 - lead] + w * placement[lead];
    } else {
      frame.root = placed[kLeft] ? placement[kLeft] : placement[kRight];
    }
    // In double support the blended root can sit too high for the leading
    // leg to reach its heel, or stretch the trailing leg straight: the root
    // must come down until every stance leg reaches its pin with the knee bent
    // at least kKneeKept of the curve's flexion.
    for (int side : {kLeft, kRight}) {
      if (!placed[side]) continue;
      const LegFrame& leg = frame.legs[side];
      const Vec3 target = placement[side] + leg.ankle;  // the ankle on its pin
      const double across = (target - frame.root - leg.hip).head<2>().norm();
      const double l1 = dims_.thigh, l2 = dims_.shank;
      const double min_knee =
          std::max(kMinKnee, kKneeKept * normative_curves().knee_flexion(leg.phase) * kDeg);
      const double reach2 = l1 * l1 + l2 * l2 + 2.0 * l1 * l2 * std::cos(min_knee);
      const double highest = target.z() - leg.hip.z() + std::sqrt(std::max(reach2 - across * across, 0.0));
      need[i] = std::max(need[i], frame.root.z() - highest);
    }
    for (int side : {kLeft, kRight}) {
      if (placed[side]) frame.legs[side].offset = placement[side];  // made relative below
    }
  }
  // The lowering is spread over a smooth bump around each frame that needs it,
  // so the root height stays smooth when a constraint ends at toe-off.
  const int half = std::max(1, static_cast<int>(std::lround(kLoweringSpread * spec_.fps)));
  for (int i = 0; i < count; ++i) {
    double lowering = 0.0;
    for (int j = std::max(0, i - half); j <= std::min(count - 1, i + half); ++j) {
      const double c = std::cos(0.5 * kPi * (i - j) / (half + 1.0));
      lowering = std::max(lowering, need[j] * c * c);
    }
    Frame& frame = frames[i];
    frame.root.z() -= lowering;
    for (LegFrame& leg : frame.legs) {
      if (leg.stance) leg.offset -= frame.root;
    }
  }
  // Swing legs glide from the offset, yaw and toe angle they left the floor
  // with to those they land with.
  for (int side : {kLeft, kRight}) {
    int i = 0;
    while (i < count) {
      if (frames[i].legs[side].stance) {
        ++i;
        continue;
      }
      int end = i;
      while (end < count && !frames[end].legs[side].stance) ++end;
      const LegFrame* before = i > 0 ? &frames[i - 1].legs[side] : nullptr;
      const LegFrame* after = end < count ? &frames[end].legs[side] : nullptr;
      for (int k = i; k < end; ++k) {
        LegFrame& leg = frames[k].legs[side];
        const double u = core::smoothstep(static_cast<double>(k - i + 1) / (end - i + 1));
        const Vec3 from_offset = before ? before->offset : Vec3::Zero();
        const Vec3 to_offset = after ? after->offset : Vec3::Zero();
        leg.offset = (1.0 - u) * from_offset + u * to_offset;
        // Yaw corrections are relative to the curve foot, which turns with the body.
        const double from_yaw = before ? before->yaw_fix : 0.0;
        const double to_yaw = after ? after->yaw_fix : 0.0;
        leg.yaw_fix = (1.0 - u) * from_yaw + u * to_yaw;
        const double release = core::smoothstep(static_cast<double>(k - i + 1) / (0.5 * (end - i + 1)));
        leg.toe_extension = before ? (1.0 - release) * before->toe_extension : 0.0;
      }
      // Where the curves would drag the toes, the ankle is lifted by a bump
      // over the swing, just high enough to keep kSwingClearance.
      double lift = 0.0;
      for (int k = i; k < end; ++k) {
        const double u = static_cast<double>(k - i + 1) / (end - i + 1);
        if (u < 0.1 || u > 0.9) continue;
        const Frame& frame = frames[k];
        const LegFrame& leg = frame.legs[side];
        const double lowest = frame.root.z() + leg.ankle.z() + leg.offset.z() + lowest_point(leg);
        lift = std::max(lift, (kSwingClearance - lowest) / std::sin(kPi * u));
      }
      for (int k = i; k < end; ++k) {
        const double u = static_cast<double>(k - i + 1) / (end - i + 1);
        frames[k].legs[side].offset.z() += lift * std::sin(kPi * u);
      }
      i = end;
    }
  }
  return frames;
}

void WalkModel::solve_leg(const Frame& frame, int side, mocap::Pose& pose) const {
  const LegFrame& leg = frame.legs[side];
  const char* const names[2][4] = {{"hip_l", "knee_l", "ankle_l", "toe_l"},
                                   {"hip_r", "knee_r", "ankle_r", "toe_r"}};
  const int hip_j = skeleton_.find(names[side][0]);
  const Vec3 hip = frame.root + leg.hip;
  const Vec3 target = frame.root + leg.ankle + leg.offset;
  const double l1 = dims_.thigh, l2 = dims_.shank;
  const double reach = std::clamp((target - hip).norm(), std::abs(l1 - l2) + 1e-6, l1 + l2 - 1e-9);
  const double cos_knee = std::clamp((reach * reach - l1 * l1 - l2 * l2) / (2.0 * l1 * l2), -1.0, 1.0);
  const Quat knee = rot_y(std::acos(cos_knee));
  const Quat thigh_curve = frame.pelvis * leg.pelvis_hip;
  const Vec3 ankle_bent = thigh_curve * (Vec3(0, 0, -l1) + knee * Vec3(0, 0, -l2));
  const Vec3 to_target = target - hip;
  // Swing the leg onto the target, then twist it about the hip-ankle line by
  // the foot's yaw correction so the knee points where the foot does.
  const Quat swing = Quat::FromTwoVectors(ankle_bent, to_target);
  const Quat twist = axis_angle(leg.yaw_fix, to_target.normalized());
  const Quat thigh = twist * swing * thigh_curve;
  const Quat shank = thigh * knee;
  pose.rotations[hip_j] = (frame.pelvis.conjugate() * thigh).normalized();
  pose.rotations[hip_j + 1] = knee;
  pose.rotations[hip_j + 2] = (shank.conjugate() * leg.foot()).normalized();
  pose.rotations[hip_j + 3] = rot_y(-leg.toe_extension);
}

mocap::Clip WalkModel::to_clip(const std::vector<Frame>& frames) const {
  mocap::Clip clip;
  clip.name = spec_.name;
  clip.skeleton = skeleton_;
  clip.fps = spec_.fps;
  const int first = warmup_frames();
  const int count = static_cast<int>(std::lround(spec_.duration * spec_.fps)) + 1;
  // The clip starts at the origin; the heading is already 0 there.
  const Vec3 shift(frames[first].root.x(), frames[first].root.y(), 0.0);
  for (int i = first; i < first + count; ++i) {
    const Frame& frame = frames[i];
    mocap::Pose pose = mocap::rest_pose(skeleton_);
    pose.translations[0] = frame.root - shift;
    pose.rotations[0] = frame.pelvis;
    for (int j = 1; j < skeleton_.size(); ++j) pose.rotations[j] = frame.upper[j];
    solve_leg(frame, kLeft, pose);
    solve_leg(frame, kRight, pose);
    clip.frames.push_back(std::move(pose));
  }
  return clip;
}

double WalkModel::measured_speed(const std::vector<Frame>& frames) const {
  const int first = warmup_frames();
  const int span = static_cast<int>(std::lround(2.0 * timing_.cycle_period * spec_.fps));
  double distance = 0.0;
  for (int i = first; i < first + span; ++i) {
    const Vec3 step = frames[i + 1].root - frames[i].root;
    const double heading = 0.5 * (frames[i].heading + frames[i + 1].heading);
    distance += step.x() * std::cos(heading) + step.y() * std::sin(heading);
  }
  return distance * spec_.fps / span;
}

}  // namespace

GaitTiming gait_timing(double speed) {
  GaitTiming timing;
  timing.cadence = std::sqrt(60.0 * speed / kWalkRatio);
  timing.cycle_period = 120.0 / timing.cadence;
  timing.stride_length = speed * timing.cycle_period;
  return timing;
}

core::Result<mocap::Clip> generate_walk(const WalkSpec& spec, const MannequinDims& dims) {
  if (!(spec.speed >= 0.3 && spec.speed <= 2.0)) {
    return core::fail(core::ErrorCode::kBadInput, "walk speed must be within 0.3..2.0 m/s");
  }
  if (!(std::abs(spec.turn_rate) <= 2.0) || !(spec.duration > 0.0) || !(spec.fps > 0.0)) {
    return core::fail(core::ErrorCode::kBadInput, "turn rate, duration or frame rate out of range");
  }
  // Secant search on the hip swing scale for the requested speed; the speed
  // grows monotonically with the hip's sagittal excursion.
  double k0 = 1.0, k1 = 1.2;
  double e0 = WalkModel(spec, dims, k0).measured_speed(WalkModel(spec, dims, k0).simulate()) - spec.speed;
  for (int iteration = 0; iteration < 30; ++iteration) {
    const WalkModel model(spec, dims, k1);
    const double e1 = model.measured_speed(model.simulate()) - spec.speed;
    if (std::abs(e1) < 1e-6 * spec.speed || e1 == e0) break;
    const double k2 = std::clamp(k1 - e1 * (k1 - k0) / (e1 - e0), 0.2, 3.0);
    k0 = k1;
    e0 = e1;
    k1 = k2;
  }
  const WalkModel model(spec, dims, k1);
  mocap::Clip clip = model.to_clip(model.simulate());
  if (std::string reason = clip.validate(); !reason.empty()) {
    return core::fail(core::ErrorCode::kInternal, "generated clip invalid: " + reason);
  }
  return clip;
}

mocap::Clip rest_clip(const MannequinDims& dims) {
  mocap::Clip clip;
  clip.name = "mannequin";
  clip.skeleton = mannequin_skeleton(dims);
  clip.fps = 30.0;
  clip.frames.push_back(mocap::rest_pose(clip.skeleton));
  return clip;
}

std::vector<WalkSpec> default_library() {
  const double d = kDeg;
  return {
      {"walk_v060_straight", 0.6, 0.0},
      {"walk_v100_straight", 1.0, 0.0},
      {"walk_v150_straight", 1.5, 0.0},
      {"walk_v100_left30", 1.0, 30 * d},
      {"walk_v100_right30", 1.0, -30 * d},
      {"walk_v100_left60", 1.0, 60 * d},
      {"walk_v100_right60", 1.0, -60 * d},
      {"walk_v060_left30", 0.6, 30 * d},
      {"walk_v060_right30", 0.6, -30 * d},
      {"walk_v150_left30", 1.5, 30 * d},
      {"walk_v150_right30", 1.5, -30 * d},
      // Slow, tight turns: what a person carrying something does in a narrow
      // room, and what lets the planner bend a path within a door's width.
      {"walk_v080_left65", 0.8, 65 * d},
      {"walk_v080_right65", 0.8, -65 * d},
      {"walk_v100_left80", 1.0, 80 * d},
      {"walk_v100_right80", 1.0, -80 * d},
  };
}

}  // namespace eugene::gaitgen
