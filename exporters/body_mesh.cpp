#include "exporters/body_mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <utility>

namespace eugene::exporters {
namespace {

using core::Transform;
using core::Vec3;

// Body segments, each with its own girth.
enum class Segment {
  kTorso,
  kHipBlock,  // pelvis to hip joint
  kThigh,
  kShank,
  kFoot,
  kToes,
  kNeck,
  kHead,
  kClavicle,  // chest to clavicle (the top of the shoulder)
  kShoulder,  // clavicle to shoulder joint
  kUpperArm,
  kForearm,
  kHand,
  kOther,
};

struct Girth {
  double start, end;  // [fraction of stature] radius at the bone's start and end
  double lateral;     // width / depth of the cross-section (1: round)
};

// Radii chosen by eye to read as an average adult at low polygon counts, not
// measured girths; slim enough that neighbouring tubes do not swallow each other.
Girth girth(Segment segment) {
  switch (segment) {
    case Segment::kTorso:
      return {0.060, 0.060, 1.5};
    case Segment::kHipBlock:
      return {0.055, 0.050, 1.0};
    case Segment::kThigh:
      return {0.045, 0.030, 1.0};
    case Segment::kShank:
      return {0.032, 0.022, 1.0};
    case Segment::kFoot:
      return {0.024, 0.014, 1.0};
    case Segment::kToes:
      return {0.014, 0.010, 1.0};
    case Segment::kNeck:
      return {0.030, 0.028, 1.0};
    case Segment::kHead:
      return {0.052, 0.046, 1.0};
    case Segment::kClavicle:
      return {0.040, 0.038, 1.0};
    case Segment::kShoulder:
      return {0.036, 0.032, 1.0};
    case Segment::kUpperArm:
      return {0.030, 0.024, 1.0};
    case Segment::kForearm:
      return {0.024, 0.018, 1.0};
    case Segment::kHand:
      return {0.018, 0.014, 1.0};
    case Segment::kOther:
      return {0.015, 0.012, 1.0};
  }
  return {0.015, 0.012, 1.0};
}

// [m] the thinnest a foot is made for a joint captured at the floor's level.
constexpr double kThinnestFoot = 0.004;
constexpr int kAround = 12;          // vertices per ring
constexpr int kCapRings = 3;         // rings in each rounded end
constexpr int kMiddleRings = 2;      // rings between the rounded ends
constexpr double kMaxCap = 0.45;     // [fraction of the tube's length] per rounded end
constexpr double kBlendGirth = 0.8;  // blend half-width at a joint [fraction of its radius]
constexpr double kMaxBlend = 0.45;   // [fraction of the shorter bone at the joint]
constexpr double kHeadTip = 0.12;    // [fraction of stature] head length when the file gives no End Site
constexpr double kHandTip = 0.10;    // [fraction of stature] hand length when the file gives no End Site

// What the skeleton's roles say about each joint and bone.
class Anatomy {
 public:
  Anatomy(const mocap::Skeleton& skeleton, const mocap::JointRoles& roles)
      : skeleton_(skeleton), role_(skeleton.size()) {
    auto set = [&](int joint, Segment segment) {
      if (joint >= 0) role_[joint] = segment;
    };
    for (int j : roles.spine) set(j, Segment::kTorso);
    set(roles.neck, Segment::kTorso);  // the bone up to the neck's base is the upper chest
    set(roles.head, Segment::kNeck);
    for (const mocap::LegRoles* leg : {&roles.left_leg, &roles.right_leg}) {
      set(leg->hip, Segment::kHipBlock);
      set(leg->knee, Segment::kThigh);
      set(leg->ankle, Segment::kShank);
      set(leg->toe, Segment::kFoot);
      if (leg->toe >= 0) distal_[leg->toe] = Segment::kToes;
      if (leg->ankle >= 0) distal_[leg->ankle] = leg->toe >= 0 ? Segment::kToes : Segment::kFoot;
    }
    for (const mocap::ArmRoles* arm : {&roles.left_arm, &roles.right_arm}) {
      set(arm->clavicle, Segment::kClavicle);
      set(arm->shoulder, arm->clavicle >= 0 ? Segment::kShoulder : Segment::kClavicle);
      set(arm->elbow, Segment::kUpperArm);
      set(arm->wrist, Segment::kForearm);
      if (arm->wrist >= 0) distal_[arm->wrist] = Segment::kHand;
    }
    if (roles.head >= 0) distal_[roles.head] = Segment::kHead;
  }

  // The segment of the bone that ends at `joint`: its own role, else the role
  // of the nearest role joint below it (the bone lies in that segment), else
  // what lies beyond the nearest role joint above it (fingers are hand).
  Segment bone_to(int joint) const {
    if (role_[joint]) return *role_[joint];
    if (const std::optional<Segment> below = nearest_below(joint)) return *below;
    return beyond(skeleton_.joints[joint].parent);
  }

  // The segment of a bone from `joint` to its End Site.
  Segment tip_of(int joint) const { return beyond(joint); }

 private:
  std::optional<Segment> nearest_below(int joint) const {
    std::vector<int> frontier = skeleton_.children(joint);
    while (!frontier.empty()) {
      std::vector<int> next;
      for (int j : frontier) {
        if (role_[j]) return role_[j];
        for (int c : skeleton_.children(j)) next.push_back(c);
      }
      frontier = std::move(next);
    }
    return std::nullopt;
  }

  Segment beyond(int joint) const {
    for (int j = joint; j >= 0; j = skeleton_.joints[j].parent) {
      if (const auto it = distal_.find(j); it != distal_.end()) return it->second;
      if (role_[j]) return Segment::kOther;
    }
    return Segment::kOther;
  }

  const mocap::Skeleton& skeleton_;
  std::vector<std::optional<Segment>> role_;  // segment of the bone ending at each role joint
  std::map<int, Segment> distal_;             // what lies beyond a chain's last role joint
};

// One bone to be covered by a tube.
struct Bone {
  int joint = 0;       // start joint, carries the tube
  int end_joint = -1;  // end joint, -1 for an End Site or a synthesised tip
  Vec3 start, end;     // [m, world, rest]
  Segment segment = Segment::kOther;
  std::string name;
};

// The two unit vectors across a bone: u toward `lateral` where possible (the
// wide side of the torso), v = axis × u.
std::pair<Vec3, Vec3> cross_section(const Vec3& axis, const Vec3& lateral) {
  for (const Vec3& guess : {lateral, Vec3::UnitZ().eval(), Vec3::UnitX().eval()}) {
    const Vec3 u = guess - guess.dot(axis) * axis;
    if (u.norm() > 0.3) return {u.normalized(), axis.cross(u.normalized())};
  }
  const Vec3 u = axis.unitOrthogonal();
  return {u, axis.cross(u)};
}

class Builder {
 public:
  Builder(const mocap::Skeleton& skeleton, int pelvis, double stature, const Vec3& lateral, BodyMesh& mesh)
      : skeleton_(skeleton), pelvis_(pelvis), stature_(stature), lateral_(lateral), mesh_(mesh) {}

  void set_blend_widths(std::vector<double> widths) { blend_ = std::move(widths); }
  void set_radius_caps(std::vector<double> caps) { caps_ = std::move(caps); }

  // Adds the tube of one bone; `blend_end` says whether the end joint carries
  // further tubes (a leaf joint's tube follows its own bone only).
  void add(const Bone& bone, bool blend_end) {
    const double length = (bone.end - bone.start).norm();
    const Vec3 axis = (bone.end - bone.start) / length;
    const Girth g = girth(bone.segment);
    const double ra = std::min(g.start * stature_, caps_[bone.joint]);
    const double rb = std::min(g.end * stature_, caps_[bone.end_joint >= 0 ? bone.end_joint : bone.joint]);
    // Rounded ends reach past joints so neighbouring tubes overlap there; an
    // End Site is the body's surface (head top, finger tip), so the tube stops.
    const double extend_start = std::min(ra, 0.5 * length);
    const double extend_end = bone.end_joint >= 0 ? std::min(rb, 0.5 * length) : 0.0;
    const double total = extend_start + length + extend_end;
    const double cap_a = std::min(ra, kMaxCap * total), cap_b = std::min(rb, kMaxCap * total);
    const Vec3 apex = bone.start - extend_start * axis;
    const auto [u, v] = cross_section(axis, lateral_);

    const int parent = skeleton_.joints[bone.joint].parent;
    const bool blend_start = bone.joint != pelvis_ && parent >= 0;

    BodyPart part;
    part.name = bone.name;
    part.joint = bone.joint;
    part.start = apex;
    part.end = apex + total * axis;
    part.first_vertex = static_cast<std::uint32_t>(mesh_.positions.size());
    part.first_triangle = static_cast<std::uint32_t>(mesh_.triangles.size());

    // Stations along the axis: (distance from the apex, radius).
    std::vector<std::pair<double, double>> stations;
    for (int k = 1; k <= kCapRings; ++k) {
      const double angle = 0.5 * core::kPi * k / kCapRings;
      stations.emplace_back(cap_a * (1.0 - std::cos(angle)), ra * std::sin(angle));
    }
    for (int k = 1; k <= kMiddleRings; ++k) {
      const double t = static_cast<double>(k) / (kMiddleRings + 1);
      stations.emplace_back(cap_a + t * (total - cap_a - cap_b), ra + t * (rb - ra));
    }
    for (int k = kCapRings; k >= 1; --k) {
      const double angle = 0.5 * core::kPi * k / kCapRings;
      stations.emplace_back(total - cap_b * (1.0 - std::cos(angle)), rb * std::sin(angle));
    }

    auto add_vertex = [&](const Vec3& position, double along) {
      mesh_.positions.push_back(position);
      mesh_.influences.push_back(weights(bone, along - extend_start, length, blend_start, blend_end));
    };
    const auto first = static_cast<std::uint32_t>(mesh_.positions.size());
    add_vertex(apex, 0.0);
    for (const auto& [along, radius] : stations)
      for (int k = 0; k < kAround; ++k) {
        const double phi = 2.0 * core::kPi * k / kAround;
        add_vertex(apex + along * axis + radius * (g.lateral * std::cos(phi) * u + std::sin(phi) * v), along);
      }
    add_vertex(apex + total * axis, total);

    const auto ring = [&](int r, int k) {
      return first + 1 + static_cast<std::uint32_t>(r * kAround + (k % kAround));
    };
    const auto last = static_cast<std::uint32_t>(mesh_.positions.size() - 1);
    const int rings = static_cast<int>(stations.size());
    for (int k = 0; k < kAround; ++k) {
      mesh_.triangles.push_back({first, ring(0, k + 1), ring(0, k)});
      for (int r = 0; r + 1 < rings; ++r) {
        mesh_.triangles.push_back({ring(r, k), ring(r, k + 1), ring(r + 1, k + 1)});
        mesh_.triangles.push_back({ring(r, k), ring(r + 1, k + 1), ring(r + 1, k)});
      }
      mesh_.triangles.push_back({last, ring(rings - 1, k), ring(rings - 1, k + 1)});
    }
    part.vertex_count = static_cast<std::uint32_t>(mesh_.positions.size()) - part.first_vertex;
    part.triangle_count = static_cast<std::uint32_t>(mesh_.triangles.size()) - part.first_triangle;
    mesh_.parts.push_back(std::move(part));
  }

 private:
  // `from_start` is the signed distance along the bone from its start joint.
  // Both tubes meeting at a joint use the same blend of the same two joints,
  // by distance from that joint, so their surfaces move together there.
  std::array<Influence, kMaxInfluences> weights(const Bone& bone, double from_start, double length,
                                                bool blend_start, bool blend_end) const {
    double to_parent = 0.0, to_end = 0.0;
    if (blend_start) {
      const double h = blend_[bone.joint];
      to_parent = 1.0 - core::smoothstep((from_start + h) / (2.0 * h));
    }
    if (blend_end && bone.end_joint >= 0) {
      const double h = blend_[bone.end_joint];
      to_end = core::smoothstep((from_start - length + h) / (2.0 * h));
    }
    std::vector<Influence> list{{bone.joint, 1.0 - to_parent - to_end}};
    if (to_parent > 0.0) list.push_back({skeleton_.joints[bone.joint].parent, to_parent});
    if (to_end > 0.0) list.push_back({bone.end_joint, to_end});
    std::erase_if(list, [](const Influence& i) { return i.weight <= 0.0; });
    std::sort(list.begin(), list.end(), [](const Influence& a, const Influence& b) {
      return a.weight != b.weight ? a.weight > b.weight : a.joint < b.joint;
    });
    std::array<Influence, kMaxInfluences> out{};
    std::copy_n(list.begin(), std::min<std::size_t>(list.size(), kMaxInfluences), out.begin());
    return out;
  }

  const mocap::Skeleton& skeleton_;
  int pelvis_;
  double stature_;
  Vec3 lateral_;
  BodyMesh& mesh_;
  std::vector<double> caps_;  // [m] per joint, the thickest a tube may be there
  std::vector<double> blend_;
};

// Area-weighted face normals, summed per vertex: each tube is closed and
// wound outward, so the result points outward.
void compute_normals(BodyMesh& mesh) {
  mesh.normals.assign(mesh.positions.size(), Vec3::Zero());
  for (const auto& t : mesh.triangles) {
    const Vec3 n =
        (mesh.positions[t[1]] - mesh.positions[t[0]]).cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
    for (std::uint32_t i : t) mesh.normals[i] += n;
  }
  for (Vec3& n : mesh.normals) n.normalize();
}

// Whether the joints stand upright: the head well above the pelvis, the
// pelvis well above the ankles (false for skeletons whose zero pose lays
// every bone along one axis, as the Bandai Namco files do).
bool stands(const std::vector<Transform>& world, const mocap::JointRoles& roles) {
  const int n = static_cast<int>(world.size());
  for (int joint : {roles.pelvis, roles.head, roles.left_leg.ankle, roles.right_leg.ankle})
    if (joint < 0 || joint >= n) return false;
  const auto z = [&](int joint) { return world[joint].translation().z(); };
  const double leg = z(roles.pelvis) - std::max(z(roles.left_leg.ankle), z(roles.right_leg.ankle));
  const double trunk = z(roles.head) - z(roles.pelvis);
  const double reach = (world[roles.head].translation() - world[roles.left_leg.ankle].translation()).norm();
  return leg > 0.3 * reach && trunk > 0.2 * reach;
}

}  // namespace

core::Result<BodyMesh> fit_body_mesh(const mocap::Skeleton& skeleton, const mocap::JointRoles& roles,
                                     const std::vector<Transform>& bind_pose,
                                     const std::vector<double>& floor_heights) {
  if (const std::string reason = skeleton.validate(); !reason.empty())
    return core::fail(core::ErrorCode::kBadInput, "cannot fit a body: " + reason);
  const int pelvis = roles.pelvis;
  if (pelvis < 0 || pelvis >= skeleton.size() || roles.left_leg.hip < 0 || roles.right_leg.hip < 0)
    return core::fail(core::ErrorCode::kBadInput, "cannot fit a body: the roles name no pelvis or hips");
  if (bind_pose.size() != skeleton.joints.size())
    return core::fail(core::ErrorCode::kBadInput,
                      "cannot fit a body: the bind pose has " + std::to_string(bind_pose.size()) +
                          " joints, the skeleton " + std::to_string(skeleton.size()));
  for (const Transform& t : bind_pose)
    if (!t.matrix().allFinite())
      return core::fail(core::ErrorCode::kBadInput, "cannot fit a body: non-finite bind pose");

  BodyMesh mesh;
  mesh.bind_pose = bind_pose;
  const int n = skeleton.size();
  std::vector<bool> in_body(n, false);
  std::vector<Vec3> position(n);
  Vec3 low = Vec3::Constant(std::numeric_limits<double>::max()), high = -low;
  for (int j = 0; j < n; ++j) {
    const int parent = skeleton.joints[j].parent;
    in_body[j] = j == pelvis || (parent >= 0 && in_body[parent]);
    position[j] = mesh.bind_pose[j].translation();
    if (!in_body[j]) continue;
    low = low.cwiseMin(position[j]);
    high = high.cwiseMax(position[j]);
    if (const auto& tip = skeleton.joints[j].end_site) {
      low = low.cwiseMin(mesh.bind_pose[j] * *tip);
      high = high.cwiseMax(mesh.bind_pose[j] * *tip);
    }
  }
  // The largest extent is the stature standing or lying, and the arm span
  // (about the same) in a T-pose.
  const double stature = (high - low).maxCoeff();
  if (!(stature > 0.3))
    return core::fail(core::ErrorCode::kBadInput, "cannot fit a body: the bind pose is under 0.3 m tall");
  const Anatomy anatomy(skeleton, roles);
  const double min_bone = 1e-3 * stature;

  std::vector<Bone> bones;
  std::vector<int> tubes_from(n, 0);
  for (int j = 0; j < n; ++j) {
    const int parent = skeleton.joints[j].parent;
    if (parent >= 0 && in_body[parent] && (position[j] - position[parent]).norm() > min_bone) {
      bones.push_back(
          {parent, j, position[parent], position[j], anatomy.bone_to(j), skeleton.joints[j].name});
      ++tubes_from[parent];
    }
  }
  for (int j = 0; j < n; ++j) {
    if (!in_body[j]) continue;
    const mocap::Joint& joint = skeleton.joints[j];
    std::optional<Vec3> tip;
    if (joint.end_site && joint.end_site->norm() > min_bone) {
      tip = mesh.bind_pose[j] * *joint.end_site;
    } else if (skeleton.children(j).empty() && joint.parent >= 0) {
      // No End Site on a head or hand: continue its bone by a typical length.
      const Segment segment = anatomy.tip_of(j);
      const Vec3 along = position[j] - position[joint.parent];
      const double size = segment == Segment::kHead ? kHeadTip : segment == Segment::kHand ? kHandTip : 0.0;
      if (size > 0.0 && along.norm() > min_bone) tip = position[j] + size * stature * along.normalized();
    }
    if (!tip) continue;
    bones.push_back({j, -1, position[j], *tip, anatomy.tip_of(j), joint.name + "_tip"});
    ++tubes_from[j];
  }

  // Blend half-width per joint: a share of the girth there, and short enough
  // that the blends at a bone's two ends never overlap.
  std::vector<double> blend(n, std::numeric_limits<double>::max());
  for (const Bone& bone : bones) {
    const double length = (bone.end - bone.start).norm();
    blend[bone.joint] = std::min(blend[bone.joint], kMaxBlend * length);
    if (bone.end_joint >= 0) {
      blend[bone.end_joint] = std::min(
          {blend[bone.end_joint], kMaxBlend * length, kBlendGirth * girth(bone.segment).end * stature});
    }
  }
  for (double& h : blend)
    if (h == std::numeric_limits<double>::max()) h = 0.05 * stature;

  const Vec3 lateral = (position[roles.left_leg.hip] - position[roles.right_leg.hip]).normalized();
  Builder builder(skeleton, pelvis, stature, lateral, mesh);
  builder.set_blend_widths(std::move(blend));
  std::vector<double> caps(n, std::numeric_limits<double>::infinity());
  for (std::size_t j = 0; j < floor_heights.size() && j < caps.size(); ++j)
    if (floor_heights[j] > 0.0) caps[j] = std::max(floor_heights[j], kThinnestFoot);
  builder.set_radius_caps(std::move(caps));
  for (const Bone& bone : bones) builder.add(bone, bone.end_joint >= 0 && tubes_from[bone.end_joint] > 0);
  compute_normals(mesh);
  return mesh;
}

core::Result<BodyMesh> fit_body_mesh(const mocap::Skeleton& skeleton, const mocap::JointRoles& roles) {
  return fit_body_mesh(skeleton, roles, mocap::forward_kinematics(skeleton, mocap::rest_pose(skeleton)));
}

std::vector<Transform> choose_bind_pose(const mocap::Clip& clip, const mocap::JointRoles& roles) {
  const mocap::Skeleton& skeleton = clip.skeleton;
  std::vector<Transform> rest = mocap::forward_kinematics(skeleton, mocap::rest_pose(skeleton));
  if (clip.frames.empty() || stands(rest, roles)) return rest;
  std::vector<Transform> first = mocap::forward_kinematics(skeleton, clip.frames.front());
  // Over the world origin, so the unposed mesh sits where a viewer looks.
  const Vec3 pelvis = first[roles.pelvis].translation();
  const Transform shift(Eigen::Translation3d(-pelvis.x(), -pelvis.y(), 0.0));
  for (Transform& t : first) t = shift * t;
  return first;
}

std::vector<Vec3> skin_positions(const BodyMesh& mesh, const std::vector<Transform>& joint_world) {
  std::vector<Transform> skinning(joint_world.size());
  for (std::size_t j = 0; j < joint_world.size() && j < mesh.bind_pose.size(); ++j)
    skinning[j] = joint_world[j] * mesh.bind_pose[j].inverse();
  std::vector<Vec3> out(mesh.positions.size(), Vec3::Zero());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i)
    for (const Influence& influence : mesh.influences[i])
      if (influence.weight > 0.0)
        out[i] += influence.weight * (skinning[influence.joint] * mesh.positions[i]);
  return out;
}

}  // namespace eugene::exporters
