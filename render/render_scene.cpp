#include "render/render_scene.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "exporters/tessellate.h"
#include "mocap/skeleton.h"

namespace eugene::render {
namespace {

using core::Vec3;

RenderMesh to_render_mesh(const exporters::ShapeMesh& shape, std::string name, Material material,
                          const Eigen::Affine3d& pose) {
  RenderMesh mesh;
  mesh.name = std::move(name);
  mesh.material = material;
  mesh.triangles = shape.triangles;
  mesh.positions.reserve(shape.positions.size());
  mesh.normals.reserve(shape.normals.size());
  for (const core::Vec3& p : shape.positions) mesh.positions.push_back(pose * p);
  for (const core::Vec3& n : shape.normals) mesh.normals.push_back((pose.linear() * n).normalized());
  return mesh;
}

int clamp_frame(int frame, std::size_t size) { return std::clamp(frame, 0, static_cast<int>(size) - 1); }

RenderMesh pose_skinned(const SkinnedMesh& s, int frame) {
  const std::vector<Eigen::Affine3d>& skin = s.skin[clamp_frame(frame, s.skin.size())];
  RenderMesh out;
  out.name = s.mesh.name;
  out.material = s.mesh.material;
  out.triangles = s.mesh.triangles;
  out.positions.resize(s.mesh.positions.size());
  out.normals.resize(s.mesh.positions.size());
  for (std::size_t i = 0; i < s.mesh.positions.size(); ++i) {
    core::Vec3 p = core::Vec3::Zero(), n = core::Vec3::Zero();
    for (const exporters::Influence& influence : s.influences[i]) {
      if (influence.weight <= 0.0) continue;
      const Eigen::Affine3d& m = skin[influence.joint];
      p += influence.weight * (m * s.mesh.positions[i]);
      n += influence.weight * (m.linear() * s.mesh.normals[i]);
    }
    out.positions[i] = p;
    // A zero blend (opposite rotations) keeps the bind normal rather than NaN.
    out.normals[i] = n.squaredNorm() > 1e-24 ? n.normalized() : s.mesh.normals[i];
  }
  return out;
}

RenderMesh pose_rigid(const RigidMesh& r, int frame) {
  const Eigen::Affine3d& pose = r.track[clamp_frame(frame, r.track.size())];
  RenderMesh out;
  out.name = r.mesh.name;
  out.material = r.mesh.material;
  out.triangles = r.mesh.triangles;
  out.positions.reserve(r.mesh.positions.size());
  out.normals.reserve(r.mesh.normals.size());
  // Normals by the inverse transpose, so a scaled node still shades right.
  const Eigen::Matrix3d normal_matrix = pose.linear().inverse().transpose();
  for (const core::Vec3& p : r.mesh.positions) out.positions.push_back(pose * p);
  for (const core::Vec3& n : r.mesh.normals) out.normals.push_back((normal_matrix * n).normalized());
  return out;
}

std::string validate_mesh(const RenderMesh& mesh) {
  if (mesh.normals.size() != mesh.positions.size())
    return mesh.name + ": normals and positions differ in count";
  for (const auto& t : mesh.triangles)
    for (std::uint32_t i : t)
      if (i >= mesh.positions.size()) return mesh.name + ": triangle index out of range";
  for (std::size_t i = 0; i < mesh.positions.size(); ++i)
    if (!mesh.positions[i].allFinite() || !mesh.normals[i].allFinite())
      return mesh.name + ": non-finite vertex";
  return {};
}

}  // namespace

void Bounds::add(const core::Vec3& p) {
  if (empty) {
    min = max = p;
    empty = false;
    return;
  }
  min = min.cwiseMin(p);
  max = max.cwiseMax(p);
}

std::vector<RenderMesh> RenderScene::posed(int frame) const {
  std::vector<RenderMesh> out;
  out.reserve(skinned.size() + rigid.size());
  for (const SkinnedMesh& s : skinned) out.push_back(pose_skinned(s, frame));
  for (const RigidMesh& r : rigid) out.push_back(pose_rigid(r, frame));
  return out;
}

Bounds RenderScene::bounds() const {
  Bounds b;
  for (const RenderMesh& mesh : fixed)
    if (mesh.material != Material::kFloor)
      for (const core::Vec3& p : mesh.positions) b.add(p);
  for (int f = 0; f < frame_count; ++f)
    for (const RenderMesh& mesh : posed(f))
      if (mesh.material != Material::kFloor)
        for (const core::Vec3& p : mesh.positions) b.add(p);
  return b;
}

std::string RenderScene::validate() const {
  if (!(fps > 0.0) || !std::isfinite(fps)) return "frame rate must be positive";
  if (frame_count < 1) return "no frames";
  for (const RenderMesh& mesh : fixed)
    if (std::string why = validate_mesh(mesh); !why.empty()) return why;
  for (const SkinnedMesh& s : skinned) {
    if (std::string why = validate_mesh(s.mesh); !why.empty()) return why;
    if (s.influences.size() != s.mesh.positions.size())
      return s.mesh.name + ": influences per vertex missing";
    if (s.skin.empty()) return s.mesh.name + ": no skinning frames";
    for (const auto& frame : s.skin)
      for (const auto& influences : s.influences)
        for (const exporters::Influence& influence : influences)
          if (influence.weight > 0.0 &&
              (influence.joint < 0 || influence.joint >= static_cast<int>(frame.size())))
            return s.mesh.name + ": influence joint out of range";
  }
  for (const RigidMesh& r : rigid) {
    if (std::string why = validate_mesh(r.mesh); !why.empty()) return why;
    if (r.track.empty()) return r.mesh.name + ": empty track";
  }
  return {};
}

core::Result<RenderScene> from_export(const exporters::ExportScene& scene) {
  RenderScene out;
  out.fps = scene.fps;
  out.cameras = scene.cameras;
  out.frame_count = 1;
  for (const scenes::Body& body : scene.environment)
    out.fixed.push_back(to_render_mesh(exporters::tessellate(body.shape), body.name,
                                       body.name == "floor" ? Material::kFloor : Material::kEnvironment,
                                       Eigen::Affine3d(body.pose.matrix())));
  for (const exporters::ExportActor& actor : scene.actors) {
    if (actor.skeleton == nullptr || actor.clip == nullptr || actor.clip->frames.empty())
      return core::fail(core::ErrorCode::kInternal,
                        "render: actor " + actor.name + " has no skeleton or clip");
    const exporters::BodyMesh& body = actor.mesh;
    if (body.bind_pose.size() != static_cast<std::size_t>(actor.skeleton->size()) ||
        body.influences.size() != body.positions.size() || body.normals.size() != body.positions.size())
      return core::fail(core::ErrorCode::kInternal,
                        "render: actor " + actor.name + "'s body does not fit its skeleton");
    SkinnedMesh s;
    s.mesh.name = actor.name + ":body";
    s.mesh.material = Material::kActor;
    s.mesh.positions = body.positions;
    s.mesh.normals = body.normals;
    s.mesh.triangles = body.triangles;
    s.influences = body.influences;
    std::vector<core::Transform> world;
    for (const mocap::Pose& pose : actor.clip->frames) {
      if (pose.rotations.size() != body.bind_pose.size())
        return core::fail(core::ErrorCode::kInternal,
                          "render: actor " + actor.name + "'s clip does not fit its skeleton");
      mocap::forward_kinematics(*actor.skeleton, pose, world);
      std::vector<Eigen::Affine3d> skin(world.size());
      for (std::size_t j = 0; j < world.size(); ++j)
        skin[j] = Eigen::Affine3d((world[j] * body.bind_pose[j].inverse()).matrix());
      s.skin.push_back(std::move(skin));
    }
    out.frame_count = std::max(out.frame_count, actor.clip->frame_count());
    out.skinned.push_back(std::move(s));
  }
  if (scene.object && !scene.object->track.empty()) {
    const exporters::ExportObject& object = *scene.object;
    for (const scenes::Body& part : object.parts) {
      RigidMesh r;
      r.mesh = to_render_mesh(exporters::tessellate(part.shape), object.name + ":" + part.name,
                              Material::kObject, Eigen::Affine3d(part.pose.matrix()));
      for (const core::Transform& pose : object.track) r.track.push_back(Eigen::Affine3d(pose.matrix()));
      out.rigid.push_back(std::move(r));
    }
    out.frame_count = std::max(out.frame_count, static_cast<int>(object.track.size()));
  }
  if (std::string why = out.validate(); !why.empty())
    return core::fail(core::ErrorCode::kInternal, "render: " + why);
  return out;
}

}  // namespace eugene::render
