#include "mocap/bvh_format.h"

#include <charconv>
#include <cmath>

namespace eugene::mocap::bvh_format {

namespace {

constexpr std::array<std::string_view, 6> kChannelNames = {"Xposition", "Yposition", "Zposition",
                                                           "Xrotation", "Yrotation", "Zrotation"};

bool equal_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

}  // namespace

std::string_view channel_name(Channel c) { return kChannelNames[static_cast<std::size_t>(c)]; }

std::optional<Channel> parse_channel(std::string_view name) {
  for (std::size_t i = 0; i < kChannelNames.size(); ++i) {
    if (equal_ignoring_case(name, kChannelNames[i])) return static_cast<Channel>(i);
  }
  return std::nullopt;
}

std::optional<std::string> parse_number(std::string_view token, double& value) {
  const char* first = token.data();
  const char* last = first + token.size();
  // Some writers print explicit plus signs; from_chars does not take them.
  if (first != last && *first == '+' && last - first > 1 && first[1] != '-') ++first;
  const auto [end, ec] = std::from_chars(first, last, value);
  if (ec == std::errc::result_out_of_range) {
    return "number '" + std::string(token) + "' is out of the range of a double";
  }
  if (ec != std::errc() || end != last) return "'" + std::string(token) + "' is not a number";
  if (!std::isfinite(value)) return "'" + std::string(token) + "' is not a finite number";
  return std::nullopt;
}

core::Quat axis_rotation(int axis, double angle) {
  return core::Quat(Eigen::AngleAxisd(angle, core::Vec3::Unit(axis)));
}

std::array<double, 3> euler_angles(const core::Quat& q, const std::array<int, 3>& axes) {
  const auto [i, j, k] = axes;
  // +1 when the axes run cyclically (XYZ, YZX, ZXY), -1 otherwise.
  const double s = j == (i + 1) % 3 ? 1.0 : -1.0;
  const core::Mat3 r = q.toRotationMatrix();
  const double cos_b = std::hypot(r(i, i), r(i, j));
  const double b = std::atan2(s * r(i, k), cos_b);
  double a = 0.0;
  double c = 0.0;
  if (cos_b > 1e-9) {
    a = std::atan2(-s * r(j, k), r(k, k));
    c = std::atan2(-s * r(i, j), r(i, i));
  } else {
    // Gimbal lock: only a + c (or a - c) is defined; put it all into a.
    const core::Mat3 m = r * axis_rotation(j, b).toRotationMatrix().transpose();
    a = std::atan2(s * m(k, j), m(j, j));
  }
  return {a, b, c};
}

}  // namespace eugene::mocap::bvh_format
