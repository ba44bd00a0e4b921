#pragma once
// Pieces of the BVH format shared by the reader and the writer (internal to
// mocap/: not for other modules). Angles in BVH files are degrees; a joint's
// rotation channels compose left to right, R = R_first * R_second * R_third,
// applied to column vectors in the joint's parent frame.

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "core/geometry.h"
#include "mocap/skeleton.h"

namespace eugene::mocap::bvh_format {

inline bool is_position(Channel c) { return c <= Channel::kZpos; }
// 0, 1, 2 for X, Y, Z.
inline int axis_of(Channel c) { return static_cast<int>(c) % 3; }
inline Channel rotation_channel(int axis) { return static_cast<Channel>(3 + axis); }
inline Channel position_channel(int axis) { return static_cast<Channel>(axis); }

// "Xposition" ... "Zrotation".
std::string_view channel_name(Channel c);
// Case-insensitive, as tools differ in capitalisation.
std::optional<Channel> parse_channel(std::string_view name);

// The whole token as a finite double (a leading '+' is accepted); on failure
// the reason, naming the token.
std::optional<std::string> parse_number(std::string_view token, double& value);

// Rotation about axis 0/1/2 by `angle` [rad].
core::Quat axis_rotation(int axis, double angle);

// Angles [rad] with q = R_axes[0](a0) * R_axes[1](a1) * R_axes[2](a2); the axes
// are distinct. The middle angle is in [-pi/2, pi/2], the others in (-pi, pi].
std::array<double, 3> euler_angles(const core::Quat& q, const std::array<int, 3>& axes);

}  // namespace eugene::mocap::bvh_format
