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

#include <assimp/BaseImporter.h>
#include <assimp/DefaultIOSystem.h>
#include <assimp/importerdesc.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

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

// Opens files for reading only and refuses any over the cap, so the files a
// mesh references (.bin buffers, .mtl libraries) are bounded like the mesh.
class CappedIoSystem : public Assimp::DefaultIOSystem {
 public:
  explicit CappedIoSystem(std::uintmax_t max_bytes) : max_bytes_(max_bytes) {}

  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (file == nullptr || mode == nullptr || std::string(mode).find_first_of("wa+") != std::string::npos)
      return nullptr;
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(file, ec);
    if (ec || size > max_bytes_) return nullptr;
    return Assimp::DefaultIOSystem::Open(file, mode);
  }

 private:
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

// Appends one instance of `source` placed by `to_output` (file node frame to
// Eugene's metres, Z up).
bool append_instance(const aiMesh& source, const Eigen::Matrix4d& to_output, std::size_t max_triangles,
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
    if (out.mesh.triangles.size() >= max_triangles) {
      out.error = "more than " + std::to_string(max_triangles) + " triangles";
      return false;
    }
    out.mesh.triangles.push_back(triangle);
  }
  return true;
}

// Walks the node hierarchy without recursion, composing node transforms, so a
// multi-node file comes out assembled and COLLADA's <unit> (which assimp puts
// in the root node's transform) is applied.
bool collect(const aiScene& scene, const Eigen::Matrix4d& file_to_output, std::size_t max_triangles,
             Collected& out) {
  struct Pending {
    const aiNode* node;
    Eigen::Matrix4d to_output;
    std::size_t depth;
  };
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
      if (!append_instance(*scene.mMeshes[index], to_output, max_triangles, out)) return false;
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

  try {
    Assimp::Importer importer;
    keep_only_allowed_importers(importer);
    importer.SetIOHandler(new CappedIoSystem(settings.max_file_bytes));  // the importer owns it
    const aiScene* scene = importer.ReadFile(
        name, aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
    if (scene == nullptr) {
      const std::string reason = importer.GetErrorString();
      return core::bad_input(name, 0, "cannot import mesh: " + (reason.empty() ? "unknown reason" : reason));
    }
    if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 || scene->mRootNode == nullptr)
      return core::bad_input(name, 0, "cannot import mesh: the file holds no complete scene");

    Collected collected;
    if (!collect(*scene, file_to_output(settings.up_axis, allowed->format, settings.metres_per_unit),
                 settings.max_triangles, collected))
      return core::bad_input(name, 0, collected.error);
    if (collected.mesh.triangles.empty()) return core::bad_input(name, 0, "the file holds no triangles");
    // Our own check of the result, whatever assimp validated.
    if (const auto reason = validate(collected.mesh)) return core::bad_input(name, 0, *reason);
    return std::move(collected.mesh);
  } catch (const std::bad_alloc&) {
    return core::bad_input(name, 0, "cannot import mesh: out of memory while reading");
  } catch (const std::exception& e) {
    return core::bad_input(name, 0, std::string("cannot import mesh: ") + e.what());
  } catch (...) {
    return core::bad_input(name, 0, "cannot import mesh: unknown failure in assimp");
  }
}

}  // namespace eugene::scenes
