#pragma once
// The geometry foot locking (foot_lock.h) plans with: where a leg reaches,
// how a heel rolls about its toe, how a contact's flicker is closed. Apart
// so that the planner reads as the plan; nothing outside foot locking uses it.

#include <optional>
#include <vector>

#include "locomotion/foot_lock.h"
#include "mocap/roles.h"

namespace eugene::locomotion::foot_geometry {

// The pelvis's forward direction on the floor: (left hip - right hip) x up.
core::Vec3 pelvis_forward(const WorldPose& world, const mocap::JointRoles& roles);

// How far `hip` must come down for `target` to be within `radius` of it
// (all [m, world]); 0 when no height reaches it (coming down cannot help).
double lowering_to_reach(const core::Vec3& hip, const core::Vec3& target, double radius);

// The point at distance `radius` from `hip` and `foot_length` from `toe`
// nearest `preferred` (all [m, world]): where an ankle turned about its toe
// comes within the leg's reach. nullopt when no such point exists.
std::optional<core::Vec3> point_within_reach(const core::Vec3& hip, double radius, const core::Vec3& toe,
                                             double foot_length, const core::Vec3& preferred);

// A foot off the floor for a frame or two within a contact (a vote
// flickering near its threshold) keeps its pins: it would hop otherwise.
void close_gaps(std::vector<unsigned char>& heel, std::vector<unsigned char>& toe, int max_gap);

// `target` with the ankle turned about `toe` (its pin [m, world]) from
// `before` no farther than `max_step` [m] on the floor, unless the leg (hip
// [m, world]) reaches no nearer than `max_reach` [m]: then as near as it
// does. (The target itself is within reach.)
FootTarget rolled_toward(const core::Vec3& before, const core::Vec3& toe, double max_step,
                         const core::Vec3& hip, double max_reach, FootTarget target);

}  // namespace eugene::locomotion::foot_geometry
