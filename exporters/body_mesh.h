#pragma once
// A low-poly body that Eugene generates for any skeleton, so an exported actor
// shows a person rather than sticks. One closed, tapered tube per bone
// (rounded ends, sizes from the bone's role: a wide torso, thighs thicker than
// forearms, an egg-shaped head), built in a bind pose (usually the rest pose)
// and smooth-skinned: both tubes meeting at a joint blend the same two joints
// with the same weights at the same distance from it, so a bent knee or elbow
// opens no crack.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/geometry.h"
#include "mocap/roles.h"
#include "mocap/skeleton.h"

namespace eugene::exporters {

// What glTF and most engines accept per vertex.
inline constexpr int kMaxInfluences = 4;

struct Influence {
  int joint = 0;        // index into the skeleton's joints
  double weight = 0.0;  // [0, 1]; unused slots have weight 0
};

// One tube: the vertices [first_vertex, first_vertex + vertex_count) and
// triangles [first_triangle, first_triangle + triangle_count) of the mesh.
struct BodyPart {
  std::string name;  // the bone's end joint name, or "<joint>_tip" for a bone to an End Site
  int joint = 0;     // the joint that carries the tube (the bone's start)
  core::Vec3 start = core::Vec3::Zero();  // [m, world, bind pose] axis start (rounded end's apex)
  core::Vec3 end = core::Vec3::Zero();    // [m, world, bind pose] axis end
  std::uint32_t first_vertex = 0, vertex_count = 0;
  std::uint32_t first_triangle = 0, triangle_count = 0;
};

struct BodyMesh {
  std::vector<core::Vec3> positions;  // [m, world] with the skeleton in bind_pose
  std::vector<core::Vec3> normals;    // unit, outward
  // Counter-clockwise seen from outside (glTF's front face).
  std::vector<std::array<std::uint32_t, 3>> triangles;
  // Per vertex, heaviest first; weights sum to 1.
  std::vector<std::array<Influence, kMaxInfluences>> influences;
  std::vector<BodyPart> parts;
  // Each joint's world transform the body was fitted in [m, world]; their
  // inverses are the skin's inverse bind matrices.
  std::vector<core::Transform> bind_pose;
};

// Fits the body to the skeleton posed at `bind_pose` (each joint's world
// transform [m, world]; it becomes BodyMesh::bind_pose). Sizes scale with the
// body's largest extent (the stature standing, the arm span in a T-pose);
// joints without a role take the size of the body segment they lie in (CMU's
// LHipJoint is part of the hip, Neck1 of the neck) and joints outside every
// segment a thin default. Joints above the pelvis (a floor-level root as in
// the Bandai Namco files) get no tube; a head or hand without End Site gets a
// tip of typical length. kBadInput when the skeleton is malformed, the bind
// pose does not match it or the body is under 0.3 m.
// `floor_heights`, per joint, is the height [m] a joint keeps above the floor
// when planted (the ankle's and toe's; 0 or missing for no limit): the tubes
// are no thicker than that there, so a planted sole meets the floor instead
// of sinking into it.
core::Result<BodyMesh> fit_body_mesh(const mocap::Skeleton& skeleton, const mocap::JointRoles& roles,
                                     const std::vector<core::Transform>& bind_pose,
                                     const std::vector<double>& floor_heights = {});
// The same in the skeleton's rest pose (mocap::rest_pose).
core::Result<BodyMesh> fit_body_mesh(const mocap::Skeleton& skeleton, const mocap::JointRoles& roles);

// The pose to fit a clip's body in [m, world per joint]: the rest pose when it
// stands upright (the mannequin's and CMU's T-poses), else the clip's first
// frame moved over the origin (the Bandai Namco rest pose lays every bone
// along one axis, which is no body shape).
std::vector<core::Transform> choose_bind_pose(const mocap::Clip& clip, const mocap::JointRoles& roles);

// Linear blend skinning: the mesh's vertices when the skeleton's joints are at
// `joint_world` (mocap::forward_kinematics of a pose) [m, world].
std::vector<core::Vec3> skin_positions(const BodyMesh& mesh, const std::vector<core::Transform>& joint_world);

}  // namespace eugene::exporters
