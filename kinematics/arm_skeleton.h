#pragma once
// The 7-DOF arm chain of a skeleton's left or right arm, and the way back
// from an IK solution to that skeleton's local joint rotations.
//
// Bone vectors are the rest offsets; the hand frame origin is the wrist's End
// Site (else the mean of its children's offsets, else the wrist itself). The
// chain frame is the frame of the shoulder's parent joint (the clavicle, or
// the chest when there is none). Body directions (up, left, forward) and the
// joints' orientations come from an anatomical pose, the rest pose unless
// another is given.
//
// Elbow: a captured elbow has 3 rotation channels, but it is driven as a
// hinge. Its axis is the documented choice hinge = normalize(upper arm ×
// body forward) in the anatomical pose (forearm flexes forward from a T-pose,
// and forward from arms hanging down); when that pose's elbow is already bent
// by more than 10° the plane of that bend defines it instead.
// Whatever twist a clip had in the elbow is carried by the 3-DOF wrist.

#include "core/error.h"
#include "kinematics/arm_ik.h"
#include "mocap/roles.h"
#include "mocap/skeleton.h"

namespace eugene::kinematics {

enum class ArmSide { kLeft, kRight };

// Anatomical limits of the left arm (the right arm gets the mirror image:
// lateral and twist signs flipped), from assets/mannequin/mannequin.yaml
// (AAOS ranges) mapped onto the swing–twist model of arm_ik.h:
//  shoulder swing: a circular cone with a horizontal axis, so arm-down and
//    overhead (flexion and abduction 180°) both lie 90° from it, turned from
//    forward toward lateral until full extension and full adduction (from arm
//    down) both lie on its rim; twist = internal rotation measured from the
//    T-pose (for the left arm +twist about the upper arm turns a forward
//    forearm down, i.e. internal rotation);
//  wrist swing: a cone around the straight wrist whose half-angle is the
//    smaller flexion/extension extreme (a circular cone cannot hold the
//    narrower radial/ulnar deviation: known slack); twist = pronation;
//  elbow: flexion, 0 = straight.
// A circular cone is an approximation: it admits some directions the AAOS
// ranges do not (e.g. a little more horizontal abduction behind the body).
struct ArmLimits {
  double elbow_flexion_min = 0.0;                         // [rad] 0 = straight
  double elbow_flexion_max = core::deg_to_rad(150.0);     // [rad]
  double shoulder_extension = core::deg_to_rad(60.0);     // [rad] backward from arm-down
  double shoulder_adduction = core::deg_to_rad(30.0);     // [rad] across the body from arm-down
  double shoulder_twist_min = core::deg_to_rad(-90.0);    // [rad] external rotation
  double shoulder_twist_max = core::deg_to_rad(70.0);     // [rad] internal rotation
  double wrist_cone_half_angle = core::deg_to_rad(70.0);  // [rad] around the straight wrist
  double wrist_twist_min = core::deg_to_rad(-80.0);       // [rad] about the hand axis
  double wrist_twist_max = core::deg_to_rad(80.0);        // [rad]
};

struct SkeletonArm {
  ArmChain chain;
  ArmSide side = ArmSide::kLeft;
  int parent = -1;  // joint whose frame is the chain frame
  int shoulder = -1, elbow = -1, wrist = -1;
};

// The arm chain of `side`. Its limits, hinge and swivel reference are laid
// out on the body as it stands in `anatomical_pose` (upright, arms down or
// out; the rest pose when null): captured skeletons often rest in poses no
// person takes (Bandai Namco's lies along one axis, arms along the spine) and
// reach a standing pose through large clavicle rotations. Fails with
// kBadInput when the roles do not form a direct shoulder → elbow → wrist
// chain or the geometry is degenerate.
core::Result<SkeletonArm> make_skeleton_arm(const mocap::Skeleton& skeleton, const mocap::JointRoles& roles,
                                            ArmSide side, const ArmLimits& limits = {},
                                            const mocap::Pose* anatomical_pose = nullptr);

// World transform of the chain frame for a pose [world].
Transform chain_frame(const SkeletonArm& arm, const mocap::Skeleton& skeleton, const mocap::Pose& pose);

// World hand frame for a pose [world]: the wrist's frame moved to the hand offset.
Transform hand_frame(const SkeletonArm& arm, const mocap::Skeleton& skeleton, const mocap::Pose& pose);

// Writes the solution into the pose: local rotations of shoulder, elbow
// (a pure hinge rotation) and wrist, and their rest offsets as translations
// (the chain assumes unanimated bone lengths).
void write_arm_pose(const SkeletonArm& arm, const ArmIkSolution& solution, mocap::Pose& pose);

}  // namespace eugene::kinematics
