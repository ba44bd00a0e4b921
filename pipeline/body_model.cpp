#include "pipeline/body_model.h"

#include <algorithm>

#include "scenes/collision_world.h"

namespace eugene::pipeline {
namespace {

constexpr double kStature = 1.75;  // [m] the adult the radii below are for

struct Role {
  BodyChain chain = BodyChain::kSpineHead;
  double radius = 0.0;  // [m] of the bone below this joint, for a 1.75 m adult
};

// The chain and bone radius of every joint, from its nearest ancestor with a role.
std::vector<Role> joint_roles(const mocap::Skeleton& skeleton, const mocap::JointRoles& roles) {
  std::vector<Role> role(skeleton.size());
  std::vector<bool> known(skeleton.size(), false);
  auto set = [&](int joint, BodyChain chain, double radius) {
    if (joint >= 0) role[joint] = {chain, radius}, known[joint] = true;
  };
  set(roles.pelvis, BodyChain::kSpineHead, 0.11);
  for (int j : roles.spine) set(j, BodyChain::kSpineHead, 0.12);
  set(roles.neck, BodyChain::kSpineHead, 0.055);
  set(roles.head, BodyChain::kSpineHead, 0.10);
  for (const auto* leg : {&roles.left_leg, &roles.right_leg}) {
    set(leg->hip, BodyChain::kLegs, 0.075);
    set(leg->knee, BodyChain::kLegs, 0.055);
    set(leg->ankle, BodyChain::kLegs, 0.045);
    set(leg->toe, BodyChain::kLegs, 0.035);
  }
  for (const auto& [arm, chain] :
       {std::pair{&roles.left_arm, BodyChain::kLeftArm}, std::pair{&roles.right_arm, BodyChain::kRightArm}}) {
    set(arm->clavicle, BodyChain::kSpineHead, 0.05);
    set(arm->shoulder, chain, 0.05);
    set(arm->elbow, chain, 0.04);
    set(arm->wrist, chain, 0.035);
  }
  // Joints without a role (fingers, twist bones, a root above the pelvis)
  // take their parent's chain; below a wrist they are fingers.
  for (int j = 0; j < skeleton.size(); ++j) {
    if (known[j]) continue;
    const int parent = skeleton.joints[j].parent;
    if (parent < 0) continue;
    role[j] = role[parent];
    const bool below_wrist =
        parent == roles.left_arm.wrist || parent == roles.right_arm.wrist || role[parent].radius <= 0.015;
    if (below_wrist) role[j].radius = 0.012;
    known[j] = true;
  }
  return role;
}

}  // namespace

const char* to_string(BodyChain chain) {
  switch (chain) {
    case BodyChain::kSpineHead:
      return "spine-head";
    case BodyChain::kLeftArm:
      return "left arm";
    case BodyChain::kRightArm:
      return "right arm";
    case BodyChain::kLegs:
      return "legs";
  }
  return "?";
}

core::Result<BodyModel> BodyModel::fit(const mocap::Skeleton& skeleton, const mocap::JointRoles& roles,
                                       const mocap::Pose& standing) {
  const std::vector<Role> role = joint_roles(skeleton, roles);
  // Stature from the rest pose: the head (or its End Site) above the lowest foot joint.
  const std::vector<core::Transform> rest = mocap::forward_kinematics(skeleton, mocap::rest_pose(skeleton));
  double top = -1e300, bottom = 1e300;
  for (int j = 0; j < skeleton.size(); ++j) {
    const core::Vec3 p = rest[j].translation();
    top = std::max(top, p.z()), bottom = std::min(bottom, p.z());
    if (const auto& tip = skeleton.joints[j].end_site) top = std::max(top, (rest[j] * *tip).z());
  }
  const double scale = top > bottom ? (top - bottom) / kStature : 1.0;

  BodyModel model;
  for (int j = 0; j < skeleton.size(); ++j) {
    const mocap::Joint& joint = skeleton.joints[j];
    auto add = [&](int upper, const core::Vec3& tip, const Role& r) {
      if (tip.norm() < 0.01 || r.radius <= 0.0) return;
      model.parts_.push_back(
          {skeleton.joints[upper].name, upper, core::Vec3::Zero(), tip, r.radius * scale, r.chain});
    };
    if (joint.parent >= 0 && (roles.pelvis < 0 || j != roles.pelvis)) {
      // A bone from the parent to this joint; the pelvis's bones to the hips
      // belong to the legs, to the spine to the torso.
      Role r = role[joint.parent];
      const bool hip = j == roles.left_leg.hip || j == roles.right_leg.hip;
      if (joint.parent == roles.pelvis)
        r = hip ? Role{BodyChain::kLegs, 0.075} : Role{BodyChain::kSpineHead, 0.11};
      add(joint.parent, joint.offset, r);
    }
    // An End Site is the surface (head top, finger tip): the capsule's cap
    // ends there rather than a radius beyond it.
    if (joint.end_site && joint.end_site->norm() > 0.0) {
      const double length = joint.end_site->norm(), radius = role[j].radius * scale;
      add(j, *joint.end_site * (std::max(length - radius, 0.01) / length), role[j]);
    }
  }
  if (model.parts_.empty())
    return core::fail(core::ErrorCode::kBadInput, "body model: no bone longer than 1 cm");
  const std::vector<Axis> standing_axes = model.axes(mocap::forward_kinematics(skeleton, standing));
  const int n = static_cast<int>(model.parts_.size());
  for (int a = 0; a < n; ++a) {
    const BodyPart& arm = model.parts_[a];
    if (arm.chain != BodyChain::kLeftArm && arm.chain != BodyChain::kRightArm) continue;
    for (int b = 0; b < n; ++b) {
      const BodyPart& other = model.parts_[b];
      if (other.chain == arm.chain ||
          (other.chain == BodyChain::kLeftArm && arm.chain == BodyChain::kRightArm))
        continue;  // the same chain, or the pair of arms counted once (left first)
      if (other.joint == skeleton.joints[arm.joint].parent) continue;  // the bone the arm hangs from
      model.self_pairs_.push_back({a, b, 0.0});
      model.self_pairs_.back().standing_overlap =
          std::max(0.0, model.overlap(model.self_pairs_.back(), standing_axes));
    }
  }
  return model;
}

double BodyModel::overlap(const SelfPair& pair, const std::vector<Axis>& axes) const {
  const Axis& a = axes[pair.arm_part];
  const Axis& b = axes[pair.other_part];
  return parts_[pair.arm_part].radius + parts_[pair.other_part].radius -
         scenes::segment_distance(a.first, a.second, b.first, b.second);
}

std::vector<BodyModel::Axis> BodyModel::axes(const std::vector<core::Transform>& joint_world) const {
  std::vector<Axis> out;
  out.reserve(parts_.size());
  for (int p = 0; p < static_cast<int>(parts_.size()); ++p) out.push_back(axis(p, joint_world));
  return out;
}

std::pair<double, int> BodyModel::deepest_self_overlap(const std::vector<core::Transform>& joint_world,
                                                       std::optional<BodyChain> chain) const {
  // Each part's axis once: an arm part is in some twenty pairs.
  const std::vector<Axis> placed = axes(joint_world);
  std::pair<double, int> deepest{0.0, -1};
  for (int i = 0; i < static_cast<int>(self_pairs_.size()); ++i) {
    const SelfPair& pair = self_pairs_[i];
    const BodyChain arm = parts_[pair.arm_part].chain, other = parts_[pair.other_part].chain;
    if (chain && arm != *chain && other != *chain) continue;
    const double beyond = overlap(pair, placed) - pair.standing_overlap;
    if (beyond > deepest.first) deepest = {beyond, i};
  }
  return deepest;
}

std::pair<core::Vec3, core::Vec3> BodyModel::axis(int part,
                                                  const std::vector<core::Transform>& joint_world) const {
  const BodyPart& p = parts_[part];
  return {joint_world[p.joint] * p.from, joint_world[p.joint] * p.to};
}

scenes::Capsule BodyModel::capsule(int part) const {
  const BodyPart& p = parts_[part];
  return scenes::Capsule{p.radius, (p.to - p.from).norm()};
}

core::Transform BodyModel::part_pose(int part, const std::vector<core::Transform>& joint_world) const {
  const BodyPart& p = parts_[part];
  const core::Transform& frame = joint_world[p.joint];
  const core::Vec3 a = frame * p.from, b = frame * p.to;
  core::Transform pose = core::Transform::Identity();
  pose.linear() = core::Quat::FromTwoVectors(core::Vec3::UnitZ(), b - a).toRotationMatrix();
  pose.translation() = 0.5 * (a + b);
  return pose;
}

SelfContact self_contact(const BodyModel& body, const mocap::Clip& clip) {
  SelfContact figure;
  std::vector<core::Transform> world;
  for (int f = 0; f < static_cast<int>(clip.frames.size()); ++f) {
    mocap::forward_kinematics(clip.skeleton, clip.frames[f], world);
    const auto [overlap, pair] = body.deepest_self_overlap(world);
    figure.frames_over += overlap > kSelfContactTolerance;
    if (pair < 0 || overlap <= figure.max_overlap_m) continue;
    const SelfPair& p = body.self_pairs()[pair];
    figure.max_overlap_m = overlap, figure.worst_frame = f;
    figure.worst_pair = body.parts()[p.arm_part].name + " in " + body.parts()[p.other_part].name;
  }
  return figure;
}

}  // namespace eugene::pipeline
