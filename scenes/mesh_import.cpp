#include "scenes/mesh_import.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <cstdio>
#include <cstring>
#include <optional>
#include <string_view>

#include <assimp/BaseImporter.h>
#include <assimp/DefaultIOSystem.h>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/importerdesc.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "core/files.h"
#include "core/isolated.h"
#include "scenes/mesh_check.h"

namespace eugene::scenes {
namespace {

namespace fs = std::filesystem;

enum class Format { kObj, kStl, kPly, kGltf, kCollada };

struct AllowedExtension {
  const char* extension;  // lower case, without the dot
  Format format;
};

constexpr std::array<AllowedExtension, 6> kAllowed = {{
    {"obj", Format::kObj},
    {"stl", Format::kStl},
    {"ply", Format::kPly},
    {"gltf", Format::kGltf},
    {"glb", Format::kGltf},
    {"dae", Format::kCollada},
}};

// Deep node trees only come from broken or hostile files; the walk stops there
// rather than exhausting memory.
constexpr std::size_t kMaxNodeDepth = 1024;

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

const AllowedExtension* find_allowed(const std::string& extension) {
  for (const AllowedExtension& allowed : kAllowed)
    if (extension == allowed.extension) return &allowed;
  return nullptr;
}

// Opens files for reading only, and only inside the mesh file's folder tree
// (symbolic links resolved) and under the size cap, so what a mesh references
// (.bin buffers, .mtl libraries, COLLADA images) can neither leave that folder
// nor be unbounded. The mesh file itself is served from the bytes the checks
// read, so a file replaced in between cannot reach the importer unchecked.
class FolderIoSystem : public Assimp::DefaultIOSystem {
 public:
  FolderIoSystem(const fs::path& main, std::string_view main_bytes, std::uintmax_t max_bytes)
      : main_(canonical(main)), root_(main_.parent_path()), main_bytes_(main_bytes), max_bytes_(max_bytes) {}

  bool Exists(const char* file) const override {
    const fs::path real = canonical(file);
    return real == main_ || (allowed(real) && Assimp::DefaultIOSystem::Exists(file));
  }

  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (file == nullptr || mode == nullptr || std::string(mode).find_first_of("wa+") != std::string::npos)
      return nullptr;
    const fs::path real = canonical(file);
    if (real == main_)
      return new Assimp::MemoryIOStream(reinterpret_cast<const std::uint8_t*>(main_bytes_.data()),
                                        main_bytes_.size());
    if (!allowed(real)) return nullptr;
    std::error_code ec;
    if (!fs::is_regular_file(real, ec) || fs::file_size(real, ec) > max_bytes_ || ec) return nullptr;
    return Assimp::DefaultIOSystem::Open(real.c_str(), mode);
  }

 private:
  // The file's real path, empty when it cannot be resolved.
  static fs::path canonical(const fs::path& file) {
    std::error_code ec;
    fs::path real = fs::weakly_canonical(fs::absolute(file, ec), ec);
    return ec ? fs::path() : real;
  }
  bool allowed(const fs::path& real) const {
    if (real.empty()) return false;
    const auto [r, f] = std::mismatch(root_.begin(), root_.end(), real.begin(), real.end());
    return r == root_.end();
  }

  fs::path main_, root_;  // canonical
  std::string_view main_bytes_;
  std::uintmax_t max_bytes_;
};

// Removes every importer whose extensions include none of ours, so a file can
// only ever be parsed by the OBJ, STL, PLY, glTF and COLLADA readers whatever
// its content. Unregistering hands the importer back to us to delete.
void keep_only_allowed_importers(Assimp::Importer& importer) {
  std::vector<Assimp::BaseImporter*> refused;
  for (std::size_t i = 0; i < importer.GetImporterCount(); ++i) {
    const aiImporterDesc* desc = importer.GetImporterInfo(i);
    bool keep = false;
    if (desc != nullptr && desc->mFileExtensions != nullptr) {
      std::string extensions = lower(desc->mFileExtensions);
      std::size_t start = 0;
      while (start < extensions.size() && !keep) {
        const std::size_t end = std::min(extensions.find(' ', start), extensions.size());
        keep = find_allowed(extensions.substr(start, end - start)) != nullptr;
        start = end + 1;
      }
    }
    if (!keep) refused.push_back(importer.GetImporter(i));
  }
  for (Assimp::BaseImporter* loader : refused) {
    if (loader != nullptr && importer.UnregisterLoader(loader) == aiReturn_SUCCESS) delete loader;
  }
}

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d result;
  result << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return result;
}

struct Collected {
  TriangleMesh mesh;
  std::string error;  // set when the file's content is unusable
};

struct CollectLimits {
  std::size_t max_triangles = 0;
  std::string triangle_cap_note;
  double max_coordinate = 0.0;  // [m]
};

// Appends one instance of `source` placed by `to_output` (file node frame to
// Eugene's metres, Z up).
bool append_instance(const aiMesh& source, const Eigen::Matrix4d& to_output, const CollectLimits& limits,
                     Collected& out) {
  if (source.mVertices == nullptr || (source.mNumFaces > 0 && source.mFaces == nullptr)) {
    out.error = "mesh '" + std::string(source.mName.C_Str()) + "' has no vertex or face data";
    return false;
  }
  const std::size_t first = out.mesh.vertices.size();
  if (first + source.mNumVertices > std::numeric_limits<std::uint32_t>::max()) {
    out.error = "too many vertices";
    return false;
  }
  for (unsigned v = 0; v < source.mNumVertices; ++v) {
    const aiVector3D& p = source.mVertices[v];
    const Eigen::Vector4d placed = to_output * Eigen::Vector4d(p.x, p.y, p.z, 1.0);
    if (!placed.allFinite()) {
      out.error =
          "mesh '" + std::string(source.mName.C_Str()) + "' vertex " + std::to_string(v) + " is not finite";
      return false;
    }
    if (placed.head<3>().cwiseAbs().maxCoeff() > limits.max_coordinate) {
      char limit[32];
      std::snprintf(limit, sizeof limit, "%g", limits.max_coordinate);
      out.error = "mesh '" + std::string(source.mName.C_Str()) + "' vertex " + std::to_string(v) +
                  " lies beyond " + limit + " m of the origin (scale or unit?)";
      return false;
    }
    out.mesh.vertices.emplace_back(placed.head<3>());
  }
  for (unsigned f = 0; f < source.mNumFaces; ++f) {
    const aiFace& face = source.mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines have no surface
    if (face.mIndices == nullptr) {
      out.error =
          "mesh '" + std::string(source.mName.C_Str()) + "' face " + std::to_string(f) + " has no indices";
      return false;
    }
    std::array<std::uint32_t, 3> triangle{};
    for (int k = 0; k < 3; ++k) {
      if (face.mIndices[k] >= source.mNumVertices) {
        out.error = "mesh '" + std::string(source.mName.C_Str()) + "' face " + std::to_string(f) +
                    " uses vertex " + std::to_string(face.mIndices[k]) + " of " +
                    std::to_string(source.mNumVertices);
        return false;
      }
      triangle[k] = static_cast<std::uint32_t>(first + face.mIndices[k]);
    }
    if (out.mesh.triangles.size() >= limits.max_triangles) {
      out.error = "more than " + std::to_string(limits.max_triangles) + " triangles";
      return false;
    }
    out.mesh.triangles.push_back(triangle);
  }
  return true;
}

// Walks the node hierarchy without recursion, composing node transforms, so a
// multi-node file comes out assembled and COLLADA's <unit> (which assimp puts
// in the root node's transform) is applied.
bool collect(const aiScene& scene, const Eigen::Matrix4d& file_to_output, const CollectLimits& limits,
             Collected& out) {
  struct Pending {
    const aiNode* node;
    Eigen::Matrix4d to_output;
    std::size_t depth;
  };
  // Every instance counted before any is expanded: a small file can place one
  // large mesh thousands of times.
  std::size_t instanced = 0;
  std::vector<std::pair<const aiNode*, std::size_t>> walk{{scene.mRootNode, 0}};
  while (!walk.empty()) {
    const auto [node, depth] = walk.back();
    walk.pop_back();
    if (node == nullptr) continue;
    if (depth > kMaxNodeDepth) {
      out.error = "node hierarchy deeper than " + std::to_string(kMaxNodeDepth);
      return false;
    }
    for (unsigned i = 0; i < node->mNumMeshes; ++i)
      if (node->mMeshes[i] < scene.mNumMeshes && scene.mMeshes[node->mMeshes[i]] != nullptr)
        instanced += scene.mMeshes[node->mMeshes[i]]->mNumFaces;
    if (instanced > limits.max_triangles) {
      out.error = "its mesh instances hold more than " + std::to_string(limits.max_triangles) + " triangles" +
                  (limits.triangle_cap_note.empty() ? "" : " (" + limits.triangle_cap_note + ")");
      return false;
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c) walk.emplace_back(node->mChildren[c], depth + 1);
  }
  std::vector<Pending> stack{{scene.mRootNode, file_to_output, 0}};
  while (!stack.empty()) {
    const Pending current = stack.back();
    stack.pop_back();
    if (current.node == nullptr) continue;
    if (current.depth > kMaxNodeDepth) {
      out.error = "node hierarchy deeper than " + std::to_string(kMaxNodeDepth);
      return false;
    }
    const Eigen::Matrix4d to_output = current.to_output * to_eigen(current.node->mTransformation);
    for (unsigned i = 0; i < current.node->mNumMeshes; ++i) {
      const unsigned index = current.node->mMeshes[i];
      if (index >= scene.mNumMeshes || scene.mMeshes[index] == nullptr) {
        out.error = "node '" + std::string(current.node->mName.C_Str()) + "' refers to a missing mesh";
        return false;
      }
      if (!append_instance(*scene.mMeshes[index], to_output, limits, out)) return false;
    }
    // Reverse order keeps the output in the file's node order (deterministic).
    for (unsigned c = current.node->mNumChildren; c-- > 0;)
      stack.push_back({current.node->mChildren[c], to_output, current.depth + 1});
  }
  return true;
}

Eigen::Matrix4d file_to_output(MeshUpAxis up_axis, Format format, double metres_per_unit) {
  if (up_axis == MeshUpAxis::kAuto)
    up_axis = (format == Format::kGltf || format == Format::kCollada) ? MeshUpAxis::kY : MeshUpAxis::kZ;
  Eigen::Matrix4d result = Eigen::Matrix4d::Identity();
  if (up_axis == MeshUpAxis::kY) {
    // (x, y, z) Y up → (x, -z, y) Z up: a rotation of +90° about X.
    result.block<3, 3>(0, 0) << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  }
  result.block<3, 3>(0, 0) *= metres_per_unit;
  return result;
}

// The mesh as bytes for the trip from the import process: vertex count,
// vertices (3 doubles each), triangle count, triangles (3 u32 each).
std::string encode(const TriangleMesh& mesh) {
  std::string bytes;
  const auto put = [&](const void* data, std::size_t size) {
    bytes.append(static_cast<const char*>(data), size);
  };
  const std::uint64_t vertices = mesh.vertices.size(), triangles = mesh.triangles.size();
  bytes.reserve(16 + vertices * 24 + triangles * 12);
  put(&vertices, 8);
  for (const core::Vec3& v : mesh.vertices) put(v.data(), 24);
  put(&triangles, 8);
  for (const auto& t : mesh.triangles) put(t.data(), 12);
  return bytes;
}

std::optional<TriangleMesh> decode(std::string_view bytes) {
  TriangleMesh mesh;
  std::size_t at = 0;
  const auto take = [&](void* data, std::size_t size) {
    if (bytes.size() - at < size) return false;
    std::memcpy(data, bytes.data() + at, size);
    at += size;
    return true;
  };
  std::uint64_t vertices = 0, triangles = 0;
  if (!take(&vertices, 8) || vertices > (bytes.size() - at) / 24) return std::nullopt;
  mesh.vertices.resize(vertices);
  for (core::Vec3& v : mesh.vertices) take(v.data(), 24);
  if (!take(&triangles, 8) || triangles != (bytes.size() - at) / 12 || (bytes.size() - at) % 12 != 0)
    return std::nullopt;
  mesh.triangles.resize(triangles);
  for (auto& t : mesh.triangles) take(t.data(), 12);
  return mesh;
}

}  // namespace

core::Result<TriangleMesh> import_mesh(const fs::path& path, const MeshImportSettings& settings) {
  const std::string name = path.string();
  const std::string extension = lower(path.extension().string());
  const AllowedExtension* allowed = extension.size() > 1 ? find_allowed(extension.substr(1)) : nullptr;
  if (allowed == nullptr) {
    return core::bad_input(
        name, 0,
        "unsupported mesh format '" + extension + "': use OBJ, STL, PLY, glTF/GLB or COLLADA (.dae)");
  }
  if (!std::isfinite(settings.metres_per_unit) || settings.metres_per_unit <= 0.0)
    return core::fail(core::ErrorCode::kUsage, "metres_per_unit must be positive and finite", name);

  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    return core::fail(core::ErrorCode::kMissingInput, "no such file (or not a regular file)", name);
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return core::fail(core::ErrorCode::kMissingInput, "cannot read: " + ec.message(), name);
  if (size > settings.max_file_bytes) {
    return core::bad_input(name, 0,
                           "file is " + std::to_string(size) + " bytes, over the limit of " +
                               std::to_string(settings.max_file_bytes));
  }

  auto bytes = core::read_file(path, static_cast<std::size_t>(settings.max_file_bytes));
  if (!bytes) return std::unexpected(bytes.error());
  MeshCheckLimits check_limits;
  check_limits.max_triangles = settings.max_triangles;
  if (auto checked = check_mesh_file(path, *bytes, check_limits); !checked)
    return core::bad_input(name, 0, "cannot import mesh: " + checked.error().message);

  const CollectLimits limits{settings.max_triangles, settings.triangle_cap_note, settings.max_coordinate};
  const Eigen::Matrix4d to_output =
      file_to_output(settings.up_axis, allowed->format, settings.metres_per_unit);
  // assimp runs in a child process: whatever it does with the file, this one
  // gets the mesh or an error.
  auto reply = core::run_isolated(
      [&]() -> core::Result<std::string> {
        Assimp::Importer importer;
        keep_only_allowed_importers(importer);
        importer.SetIOHandler(
            new FolderIoSystem(path, *bytes, settings.max_file_bytes));  // the importer owns it
        const aiScene* scene = importer.ReadFile(
            name, aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
        if (scene == nullptr) {
          const std::string reason = importer.GetErrorString();
          return core::bad_input(name, 0,
                                 "cannot import mesh: " + (reason.empty() ? "unknown reason" : reason));
        }
        if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 || scene->mRootNode == nullptr)
          return core::bad_input(name, 0, "cannot import mesh: the file holds no complete scene");
        Collected collected;
        if (!collect(*scene, to_output, limits, collected))
          return core::bad_input(name, 0, "cannot import mesh: " + collected.error);
        return encode(collected.mesh);
      },
      name);
  if (!reply) {
    core::Error error = reply.error();
    if (!error.message.starts_with("cannot import mesh") && error.code == core::ErrorCode::kBadInput)
      error.message = "cannot import mesh: the importer " + error.message;
    return std::unexpected(error);
  }
  auto mesh = decode(*reply);
  if (!mesh) return core::fail(core::ErrorCode::kInternal, "garbled mesh from the import process", name);
  if (mesh->triangles.empty()) return core::bad_input(name, 0, "the file holds no triangles");
  // Our own check of the result, whatever assimp validated.
  if (const auto reason = validate(*mesh)) return core::bad_input(name, 0, *reason);
  return std::move(*mesh);
}

}  // namespace eugene::scenes
