// BVH writing: the clip back in file units and axes, numbers in shortest
// round-trip form.

#include <charconv>
#include <cmath>

#include "core/files.h"
#include "mocap/bvh.h"
#include "mocap/bvh_format.h"

namespace eugene::mocap {

namespace {

using bvh_format::axis_of;
using bvh_format::is_position;

// Coordinates that differ by less than this [file units] are the same number
// up to the rounding of the unit and axis conversion.
constexpr double kSameCoordinate = 1e-9;
// Angles [rad] below this count as zero when a joint has fewer than 3 rotation axes.
constexpr double kZeroAngle = 1e-9;

void append_number(std::string& out, double value) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, ec == std::errc() ? end : buffer);
}

// The rotation axes of a layout in channel order, completed with the missing
// axes so every rotation can be decomposed.
std::array<int, 3> rotation_axes(const std::vector<Channel>& channels, int& given) {
  std::array<int, 3> axes{};
  given = 0;
  for (Channel c : channels) {
    if (!is_position(c)) axes[static_cast<std::size_t>(given++)] = axis_of(c);
  }
  int filled = given;
  for (int axis = 0; axis < 3; ++axis) {
    if (std::find(axes.begin(), axes.begin() + filled, axis) == axes.begin() + filled) {
      axes[static_cast<std::size_t>(filled++)] = axis;
    }
  }
  return axes;
}

// One joint's channels as written and the order its rotations are decomposed in.
struct JointTrack {
  std::vector<Channel> channels;
  std::array<int, 3> axes{};
};

class Writer {
 public:
  Writer(const Clip& clip, const BvhWriteOptions& options)
      : clip_(clip),
        scale_(options.units_per_metre),
        to_file_(up_axis_to_z_up(options.up_axis).conjugate()) {}

  std::string write();

 private:
  Vec3 to_file(const Vec3& p) const { return scale_ * (to_file_ * p); }
  Quat to_file(const Quat& q) const { return to_file_ * q * to_file_.conjugate(); }
  JointTrack plan_track(int joint) const;
  void write_joint(std::string& out, int joint, int depth) const;
  void write_vec3(std::string& out, std::string_view keyword, const Vec3& v, int depth) const;

  const Clip& clip_;
  double scale_;
  Quat to_file_;
  std::vector<JointTrack> tracks_;
  std::vector<std::vector<int>> children_;
};

JointTrack Writer::plan_track(int joint) const {
  const Joint& spec = clip_.skeleton.joints[static_cast<std::size_t>(joint)];
  JointTrack track;
  track.channels = spec.channels;
  if (track.channels.empty()) {
    using enum Channel;
    track.channels =
        joint == 0 ? std::vector{kXpos, kYpos, kZpos, kZrot, kXrot, kYrot} : std::vector{kZrot, kXrot, kYrot};
  }
  std::array<bool, 3> has_position{};
  for (Channel c : track.channels) {
    if (is_position(c)) has_position[static_cast<std::size_t>(axis_of(c))] = true;
  }
  int given = 0;
  track.axes = rotation_axes(track.channels, given);
  const Vec3 offset = to_file(spec.offset);
  std::array<bool, 3> need_position{};
  bool need_rotation = false;
  for (const Pose& pose : clip_.frames) {
    const Vec3 t = to_file(pose.translations[static_cast<std::size_t>(joint)]);
    for (int axis = 0; axis < 3; ++axis) {
      if (!has_position[axis] && std::abs(t[axis] - offset[axis]) > kSameCoordinate)
        need_position[axis] = true;
    }
    if (given < 3 && !need_rotation) {
      const auto angles =
          bvh_format::euler_angles(to_file(pose.rotations[static_cast<std::size_t>(joint)]), track.axes);
      for (int k = given; k < 3; ++k) {
        if (std::abs(angles[static_cast<std::size_t>(k)]) > kZeroAngle) need_rotation = true;
      }
    }
  }
  std::vector<Channel> added;
  for (int axis = 0; axis < 3; ++axis) {
    if (need_position[axis]) added.push_back(bvh_format::position_channel(axis));
  }
  track.channels.insert(track.channels.begin(), added.begin(), added.end());
  if (need_rotation) {
    for (int k = given; k < 3; ++k) track.channels.push_back(bvh_format::rotation_channel(track.axes[k]));
  }
  return track;
}

void Writer::write_vec3(std::string& out, std::string_view keyword, const Vec3& v, int depth) const {
  out.append(static_cast<std::size_t>(depth), '\t');
  out += keyword;
  for (int axis = 0; axis < 3; ++axis) {
    out += ' ';
    append_number(out, v[axis]);
  }
  out += '\n';
}

void Writer::write_joint(std::string& out, int joint, int depth) const {
  const Joint& spec = clip_.skeleton.joints[static_cast<std::size_t>(joint)];
  const std::string indent(static_cast<std::size_t>(depth), '\t');
  out += indent + (joint == 0 ? "ROOT " : "JOINT ") + spec.name + "\n" + indent + "{\n";
  write_vec3(out, "OFFSET", to_file(spec.offset), depth + 1);
  const auto& channels = tracks_[static_cast<std::size_t>(joint)].channels;
  out += indent + "\tCHANNELS " + std::to_string(channels.size());
  for (Channel c : channels) {
    out += ' ';
    out += bvh_format::channel_name(c);
  }
  out += '\n';
  for (int child : children_[static_cast<std::size_t>(joint)]) write_joint(out, child, depth + 1);
  if (spec.end_site) {
    out += indent + "\tEnd Site\n" + indent + "\t{\n";
    write_vec3(out, "OFFSET", to_file(*spec.end_site), depth + 2);
    out += indent + "\t}\n";
  }
  out += indent + "}\n";
}

std::string Writer::write() {
  const int joints = clip_.skeleton.size();
  children_.resize(static_cast<std::size_t>(joints));
  for (int j = 1; j < joints; ++j) {
    children_[static_cast<std::size_t>(clip_.skeleton.joints[static_cast<std::size_t>(j)].parent)].push_back(
        j);
  }
  for (int j = 0; j < joints; ++j) tracks_.push_back(plan_track(j));

  std::string out = "HIERARCHY\n";
  if (joints > 0) write_joint(out, 0, 0);
  out += "MOTION\nFrames: " + std::to_string(clip_.frames.size()) + "\nFrame Time: ";
  append_number(out, 1.0 / clip_.fps);
  out += '\n';

  // Euler angles per joint of the previous frame [deg], for unwrapping.
  std::vector<std::array<double, 3>> previous(static_cast<std::size_t>(joints));
  for (std::size_t f = 0; f < clip_.frames.size(); ++f) {
    const Pose& pose = clip_.frames[f];
    bool first_value = true;
    for (int j = 0; j < joints; ++j) {
      const JointTrack& track = tracks_[static_cast<std::size_t>(j)];
      const Vec3 t = to_file(pose.translations[static_cast<std::size_t>(j)]);
      const auto radians =
          bvh_format::euler_angles(to_file(pose.rotations[static_cast<std::size_t>(j)]), track.axes);
      std::array<double, 3> degrees{};
      for (std::size_t k = 0; k < 3; ++k) {
        degrees[k] = core::rad_to_deg(radians[k]);
        // Readers that interpolate channels need no 360-degree jumps.
        if (f > 0)
          degrees[k] += 360.0 * std::round((previous[static_cast<std::size_t>(j)][k] - degrees[k]) / 360.0);
      }
      previous[static_cast<std::size_t>(j)] = degrees;
      for (Channel c : track.channels) {
        if (!first_value) out += ' ';
        first_value = false;
        if (is_position(c)) {
          append_number(out, t[axis_of(c)]);
        } else {
          const auto k = std::find(track.axes.begin(), track.axes.end(), axis_of(c)) - track.axes.begin();
          append_number(out, degrees[static_cast<std::size_t>(k)]);
        }
      }
    }
    out += '\n';
  }
  return out;
}

}  // namespace

std::string write_bvh(const Clip& clip, const BvhWriteOptions& options) {
  return Writer(clip, options).write();
}

core::Result<void> save_bvh(const std::filesystem::path& path, const Clip& clip,
                            const BvhWriteOptions& options) {
  if (std::string reason = clip.validate(); !reason.empty()) {
    return core::fail(core::ErrorCode::kInternal, "cannot write BVH: " + reason, path.string());
  }
  return core::write_file_atomic(path, write_bvh(clip, options));
}

}  // namespace eugene::mocap
