#include "mocap/units.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "mocap/roles.h"

namespace eugene::mocap {

namespace {

struct UnitCandidate {
  const char* name;
  double metres;
};

// The CMU conversions (cgspeed) scaled the ASF data by 1/0.45 inches per unit.
constexpr std::array<UnitCandidate, 5> kUnits = {
    {{"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"in", 0.0254}, {"cmu (0.05644 m)", 0.0254 / 0.45}}};

// Head joint above the lowest foot joint of an adult in motion [m]. The
// candidates differ by factors of 2.2 and more, so a child or a crouch still
// lands on the right unit.
constexpr double kTypicalPosedHeight = 1.4;

// Enough frames for a stable median; clips can have hundreds of thousands.
constexpr int kMaxSampledFrames = 2000;

struct Landmarks {
  int head = -1;
  std::vector<int> feet;
  bool from_roles = false;
};

Landmarks role_landmarks(const Skeleton& skeleton) {
  Landmarks marks;
  const auto roles = find_roles(skeleton);
  if (!roles || roles->head < 0) return marks;
  for (const LegRoles& leg : {roles->left_leg, roles->right_leg}) {
    for (int joint : {leg.ankle, leg.toe}) {
      if (joint >= 0) marks.feet.push_back(joint);
    }
  }
  if (marks.feet.empty()) return marks;
  marks.head = roles->head;
  marks.from_roles = true;
  return marks;
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

struct AxisMeasure {
  double height = 0.0;  // median head-above-lowest-foot along the axis [file units]
  std::string head, foot;
};

// positions[f][j]: world positions of the sampled frames in file units.
AxisMeasure measure_axis(const Skeleton& skeleton, const std::vector<std::vector<Vec3>>& positions,
                         const Landmarks& roles, int axis) {
  int head = roles.head;
  std::vector<int> feet = roles.feet;
  if (!roles.from_roles) {
    // Chain tips: the highest along this axis is the head, the others may be feet.
    std::vector<int> tips;
    for (int j = 0; j < skeleton.size(); ++j) {
      if (skeleton.children(j).empty()) tips.push_back(j);
    }
    double best = -HUGE_VAL;
    for (int tip : tips) {
      std::vector<double> coordinate;
      for (const auto& frame : positions) coordinate.push_back(frame[tip][axis] - frame[0][axis]);
      if (const double m = median(coordinate); m > best) best = m, head = tip;
    }
    for (int tip : tips) {
      if (tip != head) feet.push_back(tip);
    }
    if (feet.empty()) feet.push_back(0);
  }
  std::vector<double> heights;
  std::vector<int> lowest_count(static_cast<std::size_t>(skeleton.size()), 0);
  for (const auto& frame : positions) {
    int lowest = feet.front();
    for (int foot : feet) {
      if (frame[foot][axis] < frame[lowest][axis]) lowest = foot;
    }
    ++lowest_count[static_cast<std::size_t>(lowest)];
    heights.push_back(frame[head][axis] - frame[lowest][axis]);
  }
  const auto most_often = std::ranges::max_element(lowest_count) - lowest_count.begin();
  return {median(std::move(heights)), skeleton.joints[static_cast<std::size_t>(head)].name,
          skeleton.joints[static_cast<std::size_t>(most_often)].name};
}

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0) {
  char buffer[128];
  std::snprintf(buffer, sizeof buffer, pattern, a, b, c);
  return buffer;
}

}  // namespace

const char* to_string(UpAxis axis) {
  switch (axis) {
    case UpAxis::kX:
      return "X";
    case UpAxis::kY:
      return "Y";
    case UpAxis::kZ:
      return "Z";
  }
  return "?";
}

core::Quat up_axis_to_z_up(UpAxis axis) {
  switch (axis) {
    case UpAxis::kX:
      return core::Quat(Eigen::AngleAxisd(-core::kPi / 2, Vec3::UnitY()));  // x -> z
    case UpAxis::kY:
      return core::Quat(Eigen::AngleAxisd(core::kPi / 2, Vec3::UnitX()));  // y -> z, z -> -y
    case UpAxis::kZ:
      break;
  }
  return Quat::Identity();
}

FrameConversion guess_conversion(const Clip& raw_clip, std::optional<double> metres_per_unit,
                                 std::optional<UpAxis> up_axis) {
  FrameConversion result;
  const Skeleton& skeleton = raw_clip.skeleton;
  std::vector<std::vector<Vec3>> positions;
  if (!raw_clip.frames.empty() && skeleton.size() > 0) {
    const int step = std::max(1, (raw_clip.frame_count() + kMaxSampledFrames - 1) / kMaxSampledFrames);
    for (int f = 0; f < raw_clip.frame_count(); f += step) {
      joint_positions(skeleton, raw_clip.frames[static_cast<std::size_t>(f)], positions.emplace_back());
    }
  }
  const Landmarks roles = role_landmarks(skeleton);
  std::array<AxisMeasure, 3> measures;
  if (!positions.empty()) {
    for (int axis = 0; axis < 3; ++axis) measures[axis] = measure_axis(skeleton, positions, roles, axis);
  }

  if (up_axis) {
    result.up_axis = *up_axis;
    result.up_guessed = false;
  } else {
    int best = 1;  // Y up, the BVH custom, when nothing can be measured
    for (int axis = 0; axis < 3; ++axis) {
      if (measures[axis].height > measures[best].height) best = axis;
    }
    result.up_axis = static_cast<UpAxis>(best);
  }
  const AxisMeasure& up = measures[static_cast<std::size_t>(result.up_axis)];
  result.posed_height_units = up.height;

  if (metres_per_unit) {
    result.metres_per_unit = *metres_per_unit;
    result.unit_guessed = false;
    result.unit_name = "given";
    for (const UnitCandidate& unit : kUnits) {
      if (std::abs(unit.metres - *metres_per_unit) <= 1e-12 * unit.metres) result.unit_name = unit.name;
    }
  } else if (up.height > 0.0) {
    const UnitCandidate* best = &kUnits[0];
    for (const UnitCandidate& unit : kUnits) {
      const auto error = [&](const UnitCandidate& u) {
        return std::abs(std::log(up.height * u.metres / kTypicalPosedHeight));
      };
      if (error(unit) < error(*best)) best = &unit;
    }
    result.metres_per_unit = best->metres;
    result.unit_name = best->name;
  } else {
    result.metres_per_unit = 1.0;
    result.unit_name = "m";
  }

  std::string reason = std::string("up ") + to_string(result.up_axis) + (result.up_guessed ? "" : " (given)");
  if (result.up_guessed) {
    reason += format(": head above feet by %.4g / %.4g / %.4g units along X / Y / Z", measures[0].height,
                     measures[1].height, measures[2].height);
  }
  reason += "; unit " + result.unit_name + (result.unit_guessed ? "" : " (given)");
  reason += format(": posed height %.4g units = %.3g m", up.height, up.height * result.metres_per_unit);
  reason += " ('" + up.head + "' above '" + up.foot + "', median of " + std::to_string(positions.size()) +
            " frames, " + (roles.from_roles ? "joint roles" : "chain tips: roles not found") + ")";
  if (result.unit_guessed && up.height <= 0.0) reason += ", no positive height: metres assumed";
  result.reason = std::move(reason);
  return result;
}

void apply_conversion(Clip& clip, double metres_per_unit, UpAxis up_axis) {
  const Quat r = up_axis_to_z_up(up_axis);
  const Quat r_inverse = r.conjugate();
  const auto convert = [&](const Vec3& p) -> Vec3 { return r * (metres_per_unit * p); };
  for (Joint& joint : clip.skeleton.joints) {
    joint.offset = convert(joint.offset);
    if (joint.end_site) joint.end_site = convert(*joint.end_site);
  }
  for (Pose& pose : clip.frames) {
    for (Vec3& t : pose.translations) t = convert(t);
    for (Quat& q : pose.rotations) q = (r * q * r_inverse).normalized();
  }
}

}  // namespace eugene::mocap
