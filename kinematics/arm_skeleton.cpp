#include "kinematics/arm_skeleton.h"

#include <cmath>
#include <string>

namespace eugene::kinematics {

namespace {

// World transform of one joint (a walk up the parents, not a full FK pass).
Transform joint_world(const mocap::Skeleton& skeleton, const mocap::Pose& pose, int joint) {
  Transform world = Transform::Identity();
  for (int j = joint; j >= 0; j = skeleton.joints[j].parent) {
    Transform local = Transform::Identity();
    local.translation() = pose.translations[j];
    local.linear() = pose.rotations[j].toRotationMatrix();
    world = local * world;
  }
  return world;
}

Vec3 hand_offset(const mocap::Skeleton& skeleton, int wrist) {
  if (skeleton.joints[wrist].end_site) return *skeleton.joints[wrist].end_site;
  const std::vector<int> children = skeleton.children(wrist);
  Vec3 sum = Vec3::Zero();
  for (int c : children) sum += skeleton.joints[c].offset;
  return children.empty() ? sum : Vec3(sum / static_cast<double>(children.size()));
}

}  // namespace

core::Result<SkeletonArm> make_skeleton_arm(const mocap::Skeleton& skeleton, const mocap::JointRoles& roles,
                                            ArmSide side, const ArmLimits& limits,
                                            const mocap::Pose* anatomical_pose) {
  const bool left = side == ArmSide::kLeft;
  const mocap::ArmRoles& r = left ? roles.left_arm : roles.right_arm;
  const mocap::ArmRoles& other = left ? roles.right_arm : roles.left_arm;
  const std::string name = left ? "left arm" : "right arm";
  const int n = skeleton.size();
  auto valid = [n](int j) { return j >= 0 && j < n; };
  if (!valid(r.shoulder) || !valid(r.elbow) || !valid(r.wrist) || !valid(other.shoulder) ||
      !valid(roles.pelvis) || !(valid(roles.neck) || valid(roles.head))) {
    return core::bad_input(
        "", 0, name + ": shoulder, elbow, wrist, the other shoulder, pelvis and neck/head roles are needed");
  }
  if (skeleton.joints[r.elbow].parent != r.shoulder || skeleton.joints[r.wrist].parent != r.elbow ||
      skeleton.joints[r.shoulder].parent < 0) {
    return core::bad_input(
        "", 0, name + ": shoulder, elbow and wrist must be a direct parent chain below a parent joint");
  }
  SkeletonArm arm;
  arm.side = side;
  arm.parent = skeleton.joints[r.shoulder].parent;
  arm.shoulder = r.shoulder;
  arm.elbow = r.elbow;
  arm.wrist = r.wrist;

  // The character's basis in the anatomical pose (the rest pose unless one
  // is given), and each arm joint's world rotation there: directions of the
  // body are expressed in the joint frames they are used in.
  const mocap::Pose pose = anatomical_pose ? *anatomical_pose : mocap::rest_pose(skeleton);
  std::vector<Transform> world;
  mocap::forward_kinematics(skeleton, pose, world);
  const auto at = [&](int j) -> Vec3 { return world[j].translation(); };
  const Vec3 up = (at(valid(roles.neck) ? roles.neck : roles.head) - at(roles.pelvis)).normalized();
  Vec3 to_left = left ? at(r.shoulder) - at(other.shoulder) : at(other.shoulder) - at(r.shoulder);
  to_left -= to_left.dot(up) * up;
  if (!up.allFinite() || to_left.norm() < 1e-6) {
    return core::bad_input("", 0, name + ": the anatomical pose gives no body up or left direction");
  }
  to_left.normalize();
  const Vec3 forward = to_left.cross(up);
  const Vec3 lateral = left ? to_left : Vec3(-to_left);
  const core::Mat3 in_chain = world[arm.parent].linear().transpose();     // world → chain frame
  const core::Mat3 in_shoulder = world[r.shoulder].linear().transpose();  // world → shoulder frame

  ArmChain& c = arm.chain;
  c.shoulder = skeleton.joints[r.shoulder].offset;
  c.upper_arm = skeleton.joints[r.elbow].offset;
  c.forearm = skeleton.joints[r.wrist].offset;
  c.hand = hand_offset(skeleton, r.wrist);
  if (c.upper_arm.norm() < 1e-6 || c.forearm.norm() < 1e-6) {
    return core::bad_input("", 0, name + ": zero-length upper arm or forearm");
  }
  const Vec3 upper_dir = c.upper_arm.normalized();
  const Vec3 fore_dir = c.forearm.normalized();

  // The hinge, in the shoulder's frame: the upper arm × body forward in the
  // anatomical pose, or the plane of its elbow bend when that is bent.
  const Vec3 upper_world = world[r.shoulder].linear() * upper_dir;
  const Vec3 fore_world = world[r.elbow].linear() * fore_dir;
  Vec3 hinge_world = upper_world.cross(forward);
  if (hinge_world.norm() < 1e-3) hinge_world = upper_world.cross(-up);  // upper arm along forward
  hinge_world.normalize();
  const Vec3 bend = upper_world.cross(fore_world);
  if (std::asin(std::min(1.0, bend.norm())) > core::deg_to_rad(10.0) && bend.dot(hinge_world) > 0.0) {
    hinge_world = bend.normalized();
  }
  const Vec3 hinge = (in_shoulder * hinge_world).normalized();
  c.elbow_axis = hinge;
  const double straight = elbow_straight_angle(c);
  c.elbow_min = straight + limits.elbow_flexion_min;
  c.elbow_max = straight + limits.elbow_flexion_max;

  // Cone axis at angle α from forward toward lateral: full extension
  // (-sin e, 0, -cos e) and full adduction (0, -sin d, -cos d) are equally far
  // from it when tan α = sin e / sin d.
  const double alpha = std::atan2(std::sin(limits.shoulder_extension), std::sin(limits.shoulder_adduction));
  c.shoulder_limit.bone_axis = upper_dir;
  c.shoulder_limit.cone_axis =
      (in_chain * (std::cos(alpha) * forward + std::sin(alpha) * lateral)).normalized();
  c.shoulder_limit.cone_half_angle = std::acos(-std::sin(limits.shoulder_extension) * std::cos(alpha));
  // Twist is measured from the T-pose (upper arm lateral, hinge = lateral ×
  // forward, in the chain frame), whatever the rest: the reference takes the
  // T-pose frame to the shoulder's rest frame of upper arm and hinge.
  const auto frame_of = [](const Vec3& bone, const Vec3& hinge_axis) {
    core::Mat3 m;
    m << bone, hinge_axis, bone.cross(hinge_axis);
    return m;
  };
  const Vec3 t_bone = (in_chain * lateral).normalized();
  const Vec3 t_hinge = (in_chain * lateral.cross(forward)).normalized();
  const Vec3 rest_hinge = (hinge - hinge.dot(upper_dir) * upper_dir).normalized();
  c.shoulder_limit.reference =
      Quat(core::Mat3(frame_of(upper_dir, rest_hinge) * frame_of(t_bone, t_hinge).transpose())).normalized();
  c.shoulder_limit.twist_min = left ? limits.shoulder_twist_min : -limits.shoulder_twist_max;
  c.shoulder_limit.twist_max = left ? limits.shoulder_twist_max : -limits.shoulder_twist_min;
  const Vec3 hand_dir = c.hand.norm() > 1e-6 ? Vec3(c.hand.normalized()) : fore_dir;
  c.wrist_limit.bone_axis = hand_dir;
  c.wrist_limit.cone_axis = hand_dir;
  c.wrist_limit.cone_half_angle = limits.wrist_cone_half_angle;
  c.wrist_limit.twist_min = left ? limits.wrist_twist_min : -limits.wrist_twist_max;
  c.wrist_limit.twist_max = left ? limits.wrist_twist_max : -limits.wrist_twist_min;
  c.swivel_reference = in_chain * -up;
  c.swivel_fallback = in_chain * -forward;
  if (std::string reason = c.validate(); !reason.empty()) {
    return core::bad_input("", 0, name + ": " + reason);
  }
  return arm;
}

Transform chain_frame(const SkeletonArm& arm, const mocap::Skeleton& skeleton, const mocap::Pose& pose) {
  return joint_world(skeleton, pose, arm.parent);
}

Transform hand_frame(const SkeletonArm& arm, const mocap::Skeleton& skeleton, const mocap::Pose& pose) {
  Transform hand = joint_world(skeleton, pose, arm.wrist);
  hand.translation() += hand.linear() * arm.chain.hand;
  return hand;
}

void write_arm_pose(const SkeletonArm& arm, const ArmIkSolution& solution, mocap::Pose& pose) {
  pose.rotations[arm.shoulder] = solution.shoulder;
  pose.rotations[arm.elbow] = solution.elbow;
  pose.rotations[arm.wrist] = solution.wrist;
  pose.translations[arm.shoulder] = arm.chain.shoulder;
  pose.translations[arm.elbow] = arm.chain.upper_arm;
  pose.translations[arm.wrist] = arm.chain.forearm;
}

}  // namespace eugene::kinematics
