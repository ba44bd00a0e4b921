#pragma once
// Skeleton, Pose and Clip: the motion vocabulary of every later stage.
//
// Frames: a joint's offset and local translation are in its parent's frame;
// the root's are in the world frame (Z up, metres, DESIGN §3). Joints are
// stored parents-first (parent index < own index), so a single forward pass
// computes world transforms.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/geometry.h"

namespace eugene::mocap {

using core::Quat;
using core::Transform;
using core::Vec3;

// One BVH channel; the order of a joint's channels is kept for writing back.
enum class Channel : unsigned char { kXpos, kYpos, kZpos, kXrot, kYrot, kZrot };

struct Joint {
  std::string name;
  int parent = -1;                // index into Skeleton::joints, -1 for the root
  Vec3 offset = Vec3::Zero();     // [m, parent frame] rest translation from the parent
  std::vector<Channel> channels;  // as read from BVH; empty for joints without DOF
  // End Site offset [m, this joint's frame], when the file gave one: the tip of
  // the last bone of a chain (a head top, a finger tip).
  std::optional<Vec3> end_site;
};

struct Skeleton {
  std::vector<Joint> joints;  // parents before children

  int size() const { return static_cast<int>(joints.size()); }
  // Index of the joint with exactly this name, -1 when none.
  int find(std::string_view name) const;
  std::vector<int> children(int joint) const;
  // Empty when well formed, otherwise the reason (parent order, names, finite offsets).
  std::string validate() const;
};

// One frame of motion. translations[j] is joint j's local translation
// [m, parent frame]: the root's carries the motion; the others equal their rest
// offset unless the file animated them (some exporters put positions on every
// joint). rotations[j] is joint j's local rotation, a unit quaternion.
struct Pose {
  std::vector<Vec3> translations;
  std::vector<Quat> rotations;
};

// The rest pose: identity rotations, translations equal to the offsets.
Pose rest_pose(const Skeleton& skeleton);

struct Clip {
  std::string name;  // usually the file stem
  Skeleton skeleton;
  double fps = 30.0;  // [frames/s]
  std::vector<Pose> frames;

  int frame_count() const { return static_cast<int>(frames.size()); }
  double duration() const;       // [s] between first and last frame
  std::string validate() const;  // empty when usable
};

// World transform of every joint [m, world] for one pose.
void forward_kinematics(const Skeleton& skeleton, const Pose& pose, std::vector<Transform>& world);
std::vector<Transform> forward_kinematics(const Skeleton& skeleton, const Pose& pose);

// World positions only, cheaper than full transforms [m, world].
void joint_positions(const Skeleton& skeleton, const Pose& pose, std::vector<Vec3>& positions);

// The clip sampled at another frame rate: translations interpolated linearly,
// rotations by slerp; the duration is kept (the last frame lands on or before it).
Clip resample(const Clip& clip, double fps);

// The pose at time t [s] from the clip's start, interpolated as in resample.
Pose sample(const Clip& clip, double t);

// Left/right pairs found from the joint names (Left/Right, L/R, _l/_r, ...);
// pair[j] is j's mirror joint, j itself for centre joints.
std::vector<int> mirror_pairs(const Skeleton& skeleton);

// The clip mirrored through the world XZ plane (y -> -y) with left and right
// joints swapped: a left turn becomes a right turn. The skeleton is kept; the
// rest offsets of paired joints must be mirror images for the result to look
// right (true of captured skeletons up to measurement noise).
Clip mirror(const Clip& clip);

}  // namespace eugene::mocap
