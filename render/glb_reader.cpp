#include "render/glb_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "core/files.h"
#include "core/isolated.h"
#include "scenes/mesh_check.h"

namespace eugene::render {
namespace {

using core::Vec3;

// Eugene (Z up) -> file (Y up): (x, y, z) -> (x, z, -y); its inverse is the transpose.
const Eigen::Matrix3d kToFile = (Eigen::Matrix3d() << 1, 0, 0, 0, 0, 1, 0, -1, 0).finished();

core::Vec3 to_eugene(const aiVector3D& v) { return kToFile.transpose() * core::Vec3(v.x, v.y, v.z); }

Eigen::Affine3d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return Eigen::Affine3d(e);
}

// A file-frame transform seen in Eugene's frame: C^-1 M C.
Eigen::Affine3d to_eugene(const Eigen::Affine3d& m) {
  Eigen::Affine3d c = Eigen::Affine3d::Identity();
  c.linear() = kToFile;
  return c.inverse() * m * c;
}

// The key pair around `t` [ticks], as an index and a blend factor toward the next.
template <class Key>
std::pair<unsigned, double> bracket(const Key* keys, unsigned count, double t) {
  if (count <= 1 || t <= keys[0].mTime) return {0, 0.0};
  if (t >= keys[count - 1].mTime) return {count - 1, 0.0};
  const Key* next =
      std::upper_bound(keys, keys + count, t, [](double v, const Key& k) { return v < k.mTime; });
  const auto i = static_cast<unsigned>(next - keys) - 1;
  const double span = keys[i + 1].mTime - keys[i].mTime;
  return {i, span > 0.0 ? (t - keys[i].mTime) / span : 0.0};
}

aiVector3D lerp(const aiVectorKey* keys, unsigned count, double t) {
  const auto [i, s] = bracket(keys, count, t);
  if (s == 0.0) return keys[i].mValue;
  return keys[i].mValue + static_cast<float>(s) * (keys[i + 1].mValue - keys[i].mValue);
}

aiQuaternion slerp(const aiQuatKey* keys, unsigned count, double t) {
  const auto [i, s] = bracket(keys, count, t);
  if (s == 0.0) return keys[i].mValue;
  aiQuaternion out;
  aiQuaternion::Interpolate(out, keys[i].mValue, keys[i + 1].mValue, static_cast<float>(s));
  return out.Normalize();
}

struct Walk {
  std::map<std::string, const aiNodeAnim*> channels;
  std::map<const aiNode*, bool> animated;  // the node or an ancestor has a channel
};

void mark_animated(const aiNode* node, bool parent_animated, Walk& walk) {
  const bool animated = parent_animated || walk.channels.contains(node->mName.C_Str());
  walk.animated[node] = animated;
  for (unsigned i = 0; i < node->mNumChildren; ++i) mark_animated(node->mChildren[i], animated, walk);
}

// Every node's world transform at `t` [ticks], in the file's frame.
void world_at(const aiNode* node, const Eigen::Affine3d& parent, double t, const Walk& walk,
              std::map<const aiNode*, Eigen::Affine3d>& out) {
  Eigen::Affine3d local = to_eigen(node->mTransformation);
  if (const auto it = walk.channels.find(node->mName.C_Str()); it != walk.channels.end()) {
    const aiNodeAnim* c = it->second;
    const aiVector3D p =
        c->mNumPositionKeys > 0
            ? lerp(c->mPositionKeys, c->mNumPositionKeys, t)
            : aiVector3D(local.translation().x(), local.translation().y(), local.translation().z());
    const aiVector3D s =
        c->mNumScalingKeys > 0 ? lerp(c->mScalingKeys, c->mNumScalingKeys, t) : aiVector3D(1, 1, 1);
    const aiQuaternion q =
        c->mNumRotationKeys > 0 ? slerp(c->mRotationKeys, c->mNumRotationKeys, t) : aiQuaternion();
    local = to_eigen(aiMatrix4x4(s, q, p));
  }
  const Eigen::Affine3d world = parent * local;
  out[node] = world;
  for (unsigned i = 0; i < node->mNumChildren; ++i) world_at(node->mChildren[i], world, t, walk, out);
}

void collect_mesh_nodes(const aiNode* node, std::vector<const aiNode*>& out) {
  if (node->mNumMeshes > 0) out.push_back(node);
  for (unsigned i = 0; i < node->mNumChildren; ++i) collect_mesh_nodes(node->mChildren[i], out);
}

const aiNode* find_node(const aiNode* node, const std::string& name) {
  if (name == node->mName.C_Str()) return node;
  for (unsigned i = 0; i < node->mNumChildren; ++i)
    if (const aiNode* found = find_node(node->mChildren[i], name)) return found;
  return nullptr;
}

// Positions, normals and triangles in the file's local frame converted to
// Eugene's axes (no placement yet).
RenderMesh convert_mesh(const aiMesh& mesh, std::string name, Material material) {
  RenderMesh out;
  out.name = std::move(name);
  out.material = material;
  out.positions.reserve(mesh.mNumVertices);
  out.normals.reserve(mesh.mNumVertices);
  for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
    out.positions.push_back(to_eugene(mesh.mVertices[v]));
    const core::Vec3 n = mesh.HasNormals() ? to_eugene(mesh.mNormals[v]) : core::Vec3::UnitZ();
    out.normals.push_back(n.allFinite() && n.norm() > 1e-12 ? n.normalized() : core::Vec3::UnitZ());
  }
  for (unsigned f = 0; f < mesh.mNumFaces; ++f)
    if (mesh.mFaces[f].mNumIndices == 3)  // points and lines are not drawn
      out.triangles.push_back(
          {mesh.mFaces[f].mIndices[0], mesh.mFaces[f].mIndices[1], mesh.mFaces[f].mIndices[2]});
  return out;
}

double infer_fps(const aiAnimation& animation) {
  double smallest = 0.0;
  const auto consider = [&](double a, double b) {
    const double d = b - a;
    if (d > 0.0 && (smallest == 0.0 || d < smallest)) smallest = d;
  };
  for (unsigned c = 0; c < animation.mNumChannels; ++c) {
    const aiNodeAnim* ch = animation.mChannels[c];
    for (unsigned k = 1; k < ch->mNumRotationKeys; ++k)
      consider(ch->mRotationKeys[k - 1].mTime, ch->mRotationKeys[k].mTime);
    for (unsigned k = 1; k < ch->mNumPositionKeys; ++k)
      consider(ch->mPositionKeys[k - 1].mTime, ch->mPositionKeys[k].mTime);
  }
  const double ticks = animation.mTicksPerSecond > 0.0 ? animation.mTicksPerSecond : 1.0;
  if (smallest == 0.0) return 30.0;
  return std::round(ticks / smallest * 1000.0) / 1000.0;
}

core::Result<RenderScene> convert(const aiScene& scene, const std::string& file, std::optional<double> fps) {
  Walk walk;
  const aiAnimation* animation = scene.mNumAnimations > 0 ? scene.mAnimations[0] : nullptr;
  RenderScene out;
  double ticks_per_second = 1.0;
  if (animation != nullptr) {
    for (unsigned c = 0; c < animation->mNumChannels; ++c)
      walk.channels[animation->mChannels[c]->mNodeName.C_Str()] = animation->mChannels[c];
    ticks_per_second = animation->mTicksPerSecond > 0.0 ? animation->mTicksPerSecond : 1.0;
    out.fps = fps.value_or(infer_fps(*animation));
    out.frame_count = 1 + static_cast<int>(std::lround(animation->mDuration / ticks_per_second * out.fps));
  } else {
    out.fps = fps.value_or(30.0);
  }
  if (!(out.fps > 0.0) || out.frame_count < 1 || out.frame_count > 1'000'000)
    return core::bad_input(file, 0, "animation timing is unusable");
  mark_animated(scene.mRootNode, false, walk);

  std::vector<std::map<const aiNode*, Eigen::Affine3d>> world(out.frame_count);
  for (int f = 0; f < out.frame_count; ++f)
    world_at(scene.mRootNode, Eigen::Affine3d::Identity(), f / out.fps * ticks_per_second, walk, world[f]);

  std::vector<const aiNode*> mesh_nodes;
  collect_mesh_nodes(scene.mRootNode, mesh_nodes);
  for (const aiNode* node : mesh_nodes) {
    const std::string node_name = node->mName.C_Str();
    for (unsigned m = 0; m < node->mNumMeshes; ++m) {
      if (node->mMeshes[m] >= scene.mNumMeshes) return core::bad_input(file, 0, "mesh index out of range");
      const aiMesh& mesh = *scene.mMeshes[node->mMeshes[m]];
      if (mesh.HasBones()) {
        SkinnedMesh s;
        s.mesh = convert_mesh(mesh, node_name, Material::kActor);
        // Every vertex's influences, the heaviest exporters::kMaxInfluences kept and renormalised.
        std::vector<std::vector<exporters::Influence>> all(mesh.mNumVertices);
        std::vector<const aiNode*> bone_nodes;
        for (unsigned b = 0; b < mesh.mNumBones; ++b) {
          const aiBone& bone = *mesh.mBones[b];
          const aiNode* bone_node = find_node(scene.mRootNode, bone.mName.C_Str());
          if (bone_node == nullptr)
            return core::bad_input(file, 0, std::string("bone ") + bone.mName.C_Str() + " has no node");
          bone_nodes.push_back(bone_node);
          for (unsigned w = 0; w < bone.mNumWeights; ++w)
            if (bone.mWeights[w].mVertexId < mesh.mNumVertices && bone.mWeights[w].mWeight > 0.0f)
              all[bone.mWeights[w].mVertexId].push_back({static_cast<int>(b), bone.mWeights[w].mWeight});
        }
        s.influences.resize(mesh.mNumVertices);
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
          std::stable_sort(all[v].begin(), all[v].end(),
                           [](const exporters::Influence& a, const exporters::Influence& b) {
                             return a.weight > b.weight;
                           });
          double total = 0.0;
          for (std::size_t k = 0; k < all[v].size() && k < exporters::kMaxInfluences; ++k)
            total += all[v][k].weight;
          for (std::size_t k = 0; k < all[v].size() && k < exporters::kMaxInfluences; ++k)
            s.influences[v][k] = {all[v][k].joint, all[v][k].weight / total};
        }
        for (int f = 0; f < out.frame_count; ++f) {
          std::vector<Eigen::Affine3d> skin(mesh.mNumBones);
          for (unsigned b = 0; b < mesh.mNumBones; ++b)
            skin[b] = to_eugene(world[f].at(bone_nodes[b]) * to_eigen(mesh.mBones[b]->mOffsetMatrix));
          s.skin.push_back(std::move(skin));
        }
        out.skinned.push_back(std::move(s));
      } else if (walk.animated.at(node)) {
        RigidMesh r;
        r.mesh = convert_mesh(mesh, node_name, Material::kObject);
        for (int f = 0; f < out.frame_count; ++f) r.track.push_back(to_eugene(world[f].at(node)));
        out.rigid.push_back(std::move(r));
      } else {
        RenderMesh placed =
            convert_mesh(mesh, node_name, node_name == "floor" ? Material::kFloor : Material::kEnvironment);
        const Eigen::Affine3d pose = to_eugene(world[0].at(node));
        const Eigen::Matrix3d normal_matrix = pose.linear().inverse().transpose();
        for (core::Vec3& p : placed.positions) p = pose * p;
        for (core::Vec3& n : placed.normals) n = (normal_matrix * n).normalized();
        out.fixed.push_back(std::move(placed));
      }
    }
  }
  // Cameras at their node's first-frame pose: a glTF camera looks down its
  // node's -Z with +Y up. assimp keeps the vertical field of view as
  // mHorizontalFOV when the file gives no aspect ratio (as Eugene writes),
  // and scales it by the ratio when there is one.
  for (unsigned c = 0; c < scene.mNumCameras; ++c) {
    const aiCamera& ai = *scene.mCameras[c];
    const aiNode* node = find_node(scene.mRootNode, ai.mName.C_Str());
    if (node == nullptr) continue;
    const Eigen::Affine3d pose = to_eugene(world[0].at(node));
    scenes::Camera camera;
    camera.name = ai.mName.C_Str();
    camera.eye = pose.translation();
    camera.target = camera.eye + pose.linear() * to_eugene(aiVector3D(0, 0, -1));
    camera.fov = ai.mAspect > 0.0f ? 2.0 * std::atan(std::tan(0.5 * ai.mHorizontalFOV) / ai.mAspect)
                                   : static_cast<double>(ai.mHorizontalFOV);
    if (camera.eye.allFinite() && camera.target.allFinite() && camera.fov > 0.0 && camera.fov < core::kPi)
      out.cameras.push_back(camera);
  }
  if (std::string why = out.validate(); !why.empty()) return core::bad_input(file, 0, why);
  return out;
}

// A RenderScene as bytes, for the trip from the reading process: plain
// little-endian values, vectors prefixed by their length.
class SceneWriter {
 public:
  template <class T>
  void pod(const T& v) {
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void text(const std::string& s) {
    pod(static_cast<std::uint64_t>(s.size()));
    bytes_ += s;
  }
  void affine(const Eigen::Affine3d& a) {
    bytes_.append(reinterpret_cast<const char*>(a.data()), 16 * sizeof(double));
  }
  void mesh(const RenderMesh& m) {
    text(m.name);
    pod(m.material);
    pod(static_cast<std::uint64_t>(m.positions.size()));
    for (std::size_t i = 0; i < m.positions.size(); ++i) pod(m.positions[i]), pod(m.normals[i]);
    pod(static_cast<std::uint64_t>(m.triangles.size()));
    for (const auto& t : m.triangles) pod(t);
  }
  std::string scene(const RenderScene& s) {
    pod(s.fps), pod(s.frame_count);
    pod(static_cast<std::uint64_t>(s.fixed.size()));
    for (const RenderMesh& m : s.fixed) mesh(m);
    pod(static_cast<std::uint64_t>(s.skinned.size()));
    for (const SkinnedMesh& m : s.skinned) {
      mesh(m.mesh);
      for (const auto& influences : m.influences) pod(influences);
      pod(static_cast<std::uint64_t>(m.skin.size()));
      for (const auto& frame : m.skin) {
        pod(static_cast<std::uint64_t>(frame.size()));
        for (const Eigen::Affine3d& a : frame) affine(a);
      }
    }
    pod(static_cast<std::uint64_t>(s.rigid.size()));
    for (const RigidMesh& m : s.rigid) {
      mesh(m.mesh);
      pod(static_cast<std::uint64_t>(m.track.size()));
      for (const Eigen::Affine3d& a : m.track) affine(a);
    }
    pod(static_cast<std::uint64_t>(s.cameras.size()));
    for (const scenes::Camera& c : s.cameras) text(c.name), pod(c.eye), pod(c.target), pod(c.fov);
    return std::move(bytes_);
  }

 private:
  std::string bytes_;
};

class SceneReader {
 public:
  explicit SceneReader(std::string_view bytes) : bytes_(bytes) {}
  template <class T>
  void pod(T& v) {
    if (bytes_.size() - at_ < sizeof v) {
      ok_ = false;
      return;
    }
    std::memcpy(static_cast<void*>(&v), bytes_.data() + at_, sizeof v);  // plain values and Eigen vectors
    at_ += sizeof v;
  }
  // A count no larger than the bytes left could hold at `unit` bytes each.
  std::size_t count(std::size_t unit) {
    std::uint64_t n = 0;
    pod(n);
    if (!ok_ || n > (bytes_.size() - at_) / std::max<std::size_t>(unit, 1)) ok_ = false;
    return ok_ ? static_cast<std::size_t>(n) : 0;
  }
  void text(std::string& s) {
    const std::size_t n = count(1);
    s.assign(bytes_.substr(at_, n));
    at_ += n;
  }
  void affine(Eigen::Affine3d& a) {
    if (bytes_.size() - at_ < 16 * sizeof(double)) {
      ok_ = false;
      return;
    }
    std::memcpy(a.data(), bytes_.data() + at_, 16 * sizeof(double));
    at_ += 16 * sizeof(double);
  }
  void mesh(RenderMesh& m) {
    text(m.name);
    pod(m.material);
    m.positions.resize(count(2 * sizeof(core::Vec3)));
    m.normals.resize(m.positions.size());
    for (std::size_t i = 0; i < m.positions.size(); ++i) pod(m.positions[i]), pod(m.normals[i]);
    m.triangles.resize(count(sizeof(m.triangles[0])));
    for (auto& t : m.triangles) pod(t);
  }
  std::optional<RenderScene> scene() {
    RenderScene s;
    // The fewest bytes each element takes, so that a garbled count cannot
    // make the reader allocate more than the reply could hold.
    constexpr std::size_t kMesh = 3 * sizeof(std::uint64_t) + sizeof(RenderMesh::material);
    constexpr std::size_t kCamera = sizeof(std::uint64_t) + 2 * sizeof(core::Vec3) + sizeof(double);
    pod(s.fps), pod(s.frame_count);
    s.fixed.resize(count(kMesh));
    for (RenderMesh& m : s.fixed) mesh(m);
    s.skinned.resize(count(kMesh + sizeof(std::uint64_t)));
    for (SkinnedMesh& m : s.skinned) {
      mesh(m.mesh);
      m.influences.resize(m.mesh.positions.size());
      for (auto& influences : m.influences) pod(influences);
      m.skin.resize(count(8));
      for (auto& frame : m.skin) {
        frame.resize(count(16 * sizeof(double)));
        for (Eigen::Affine3d& a : frame) affine(a);
      }
    }
    s.rigid.resize(count(kMesh + sizeof(std::uint64_t)));
    for (RigidMesh& m : s.rigid) {
      mesh(m.mesh);
      m.track.resize(count(16 * sizeof(double)));
      for (Eigen::Affine3d& a : m.track) affine(a);
    }
    s.cameras.resize(count(kCamera));
    for (scenes::Camera& c : s.cameras) text(c.name), pod(c.eye), pod(c.target), pod(c.fov);
    if (!ok_ || at_ != bytes_.size()) return std::nullopt;
    return s;
  }

 private:
  std::string_view bytes_;
  std::size_t at_ = 0;
  bool ok_ = true;
};

}  // namespace

core::Result<RenderScene> read_gltf_scene(const std::filesystem::path& path, std::optional<double> fps) {
  constexpr std::size_t kMaxBytes = 1u << 30;
  constexpr std::size_t kMaxTriangles = 20'000'000;
  const std::string file = path.string();
  const std::string extension = path.extension().string();
  if (extension != ".glb" && extension != ".gltf")
    return core::bad_input(file, 0, "expected a .glb or .gltf file");
  // Only assimp's glTF importers may parse the file: the GLB magic, or a JSON object.
  auto head = core::read_file(path, kMaxBytes);
  if (!head) return std::unexpected(head.error());
  if (extension == ".glb" ? head->rfind("glTF", 0) != 0
                          : head->find_first_not_of(" \t\r\n") == std::string::npos ||
                                (*head)[head->find_first_not_of(" \t\r\n")] != '{')
    return core::bad_input(file, 0, "not a glTF 2.0 file");
  // The structure first, then assimp in a child process: a hostile file
  // gets an error, not a crash of `eugene render`.
  scenes::MeshCheckLimits limits;
  limits.max_triangles = kMaxTriangles;
  if (auto checked = scenes::check_mesh_file(path, *head, limits); !checked) {
    core::Error error = checked.error();
    error.message = "cannot draw it: " + error.message;
    return std::unexpected(error);
  }
  auto reply = core::run_isolated(
      [&]() -> core::Result<std::string> {
        Assimp::Importer importer;
        const unsigned flags =
            aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_GenSmoothNormals;
        const aiScene* scene = extension == ".glb"
                                   ? importer.ReadFileFromMemory(head->data(), head->size(), flags, "glb")
                                   : importer.ReadFile(file, flags);
        if (scene == nullptr || scene->mRootNode == nullptr ||
            (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0)
          return core::bad_input(file, 0, std::string("assimp cannot read it: ") + importer.GetErrorString());
        auto converted = convert(*scene, file, fps);
        if (!converted) return std::unexpected(converted.error());
        return SceneWriter().scene(*converted);
      },
      file);
  if (!reply) {
    core::Error error = reply.error();
    if (error.code == core::ErrorCode::kBadInput && error.file == file &&
        !error.message.starts_with("assimp"))
      error.message = "reading it " + error.message;
    return std::unexpected(error);
  }
  auto scene = SceneReader(*reply).scene();
  if (!scene) return core::fail(core::ErrorCode::kInternal, "garbled scene from the reading process", file);
  return std::move(*scene);
}

}  // namespace eugene::render
