#pragma once
// What the frame renderer draws: triangle meshes in Eugene's world frame
// (Z up, metres), each tagged with a material that picks its colour. A
// RenderScene is built once from an exporters::ExportScene (or read back from a GLB,
// render/glb_reader.h) and posed per frame: static meshes are kept as they
// are, skinned meshes are posed by linear blend skinning, rigid meshes by
// their track.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/error.h"
#include "core/geometry.h"
#include "exporters/body_mesh.h"
#include "exporters/export_scene.h"
#include "scenes/scene.h"

namespace eugene::render {

enum class Material : std::uint8_t { kFloor, kEnvironment, kActor, kObject };

struct RenderMesh {
  std::string name;
  Material material = Material::kEnvironment;
  std::vector<core::Vec3> positions;  // [m, world] (local frame in RigidMesh/SkinnedMesh)
  std::vector<core::Vec3> normals;    // unit, one per position
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

// A mesh moved by linear blend skinning: vertex i posed at frame f is
// sum_k weight_k * skin[f][joint_k] * positions[i] (normals by the linear part,
// renormalised).
struct SkinnedMesh {
  RenderMesh mesh;  // bind pose [m, world]
  std::vector<std::array<exporters::Influence, exporters::kMaxInfluences>>
      influences;  // per vertex, weights sum to 1
  // Per frame, per joint: joint world transform times inverse bind matrix
  // [bind world -> posed world, m].
  std::vector<std::vector<Eigen::Affine3d>> skin;
};

// A mesh carried by one transform per frame (a single entry: static).
struct RigidMesh {
  RenderMesh mesh;                     // [m, local]
  std::vector<Eigen::Affine3d> track;  // local -> world per frame [m, world]
};

struct Bounds {
  core::Vec3 min = core::Vec3::Zero(), max = core::Vec3::Zero();  // [m, world]
  bool empty = true;
  void add(const core::Vec3& p);
};

struct RenderScene {
  std::vector<RenderMesh> fixed;  // static [m, world]
  std::vector<SkinnedMesh> skinned;
  std::vector<RigidMesh> rigid;
  double fps = 30.0;                    // [frames/s]
  int frame_count = 1;                  // frames 0 .. frame_count - 1
  std::vector<scenes::Camera> cameras;  // [m, world] those the input defines

  // The skinned and rigid meshes posed at `frame` [m, world], clamped to the
  // last frame of each track. `fixed` is not copied: draw it alongside.
  std::vector<RenderMesh> posed(int frame) const;
  // Everything drawn over all frames, floor bodies excepted (a large floor
  // would otherwise decide the framing) [m, world].
  Bounds bounds() const;
  // Empty when usable, else why (sizes, indices, finiteness).
  std::string validate() const;
};

// Environment bodies tessellated once (a body named "floor" gets the floor
// material), each actor's exporters::BodyMesh skinned by its clip's forward kinematics,
// the object's parts carried by its track. kInternal when the scene is
// inconsistent (missing skeleton or clip, mismatched sizes).
core::Result<RenderScene> from_export(const exporters::ExportScene& scene);

}  // namespace eugene::render
