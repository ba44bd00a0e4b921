#include "exporters/gltf_files.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/files.h"

namespace eugene::exporters {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

void collect_extensions(const Json& value, std::set<std::string>& found) {
  if (value.is_object()) {
    for (const auto& [key, item] : value.items()) {
      if (key == "extensions" && item.is_object())
        for (const auto& [name, ignored] : item.items()) found.insert(name);
      collect_extensions(item, found);
    }
  } else if (value.is_array()) {
    for (const Json& item : value) collect_extensions(item, found);
  }
}

// Skin attributes are vertex data, but assimp 5.2 leaves their buffer views
// without the vertex-buffer target the validator expects.
void mark_vertex_views(Json& gltf) {
  constexpr int kArrayBuffer = 34962;
  for (const Json& mesh : gltf.value("meshes", Json::array()))
    for (const Json& primitive : mesh.value("primitives", Json::array()))
      for (const char* attribute : {"JOINTS_0", "WEIGHTS_0"}) {
        const Json& attributes = primitive.value("attributes", Json::object());
        if (!attributes.contains(attribute)) continue;
        const Json& accessor = gltf["accessors"][attributes[attribute].get<std::size_t>()];
        Json& view = gltf["bufferViews"][accessor.value("bufferView", std::size_t{0})];
        if (!view.contains("target")) view["target"] = kArrayBuffer;
      }
}

// assimp 5.2 writes one skin for every skinned mesh, so importers (Blender)
// make one armature of all actors. Each "<actor>:body" node gets a skin of
// its own actor's joints (assimp lists them contiguously, actor by actor),
// with its slice of the inverse bind matrices and its JOINTS_0 indices
// shifted into it (`buffer` is the binary buffer the accessors point into).
core::Result<void> split_skins(Json& gltf, std::string& buffer, const std::string& out) {
  if (!gltf.contains("skins") || gltf["skins"].size() != 1) return {};
  const auto bad = [&](const std::string& why) {
    return core::fail(core::ErrorCode::kInternal, "cannot give each actor its skin: " + why, out);
  };
  const Json merged = gltf["skins"][0];
  const std::vector<std::size_t> all = merged["joints"].get<std::vector<std::size_t>>();
  const Json ibm = gltf["accessors"][merged["inverseBindMatrices"].get<std::size_t>()];
  Json& nodes = gltf["nodes"];
  Json skins = Json::array();
  for (Json& node : nodes) {
    if (!node.contains("skin")) continue;
    const std::string name = node.value("name", "");
    const std::string suffix = ":body";
    if (name.size() <= suffix.size() || !name.ends_with(suffix)) return bad("skinned node '" + name + "'");
    const std::string prefix = name.substr(0, name.size() - suffix.size()) + ":";
    std::size_t first = all.size(), last = 0;
    for (std::size_t i = 0; i < all.size(); ++i) {
      if (!nodes[all[i]].value("name", "").starts_with(prefix)) continue;
      first = std::min(first, i);
      last = i;
    }
    if (first > last) return bad("no joints for '" + name + "'");
    Json skin = {{"name", name}, {"joints", Json::array()}};
    for (std::size_t i = first; i <= last; ++i) {
      if (!nodes[all[i]].value("name", "").starts_with(prefix))
        return bad("joints of '" + name + "' interleaved");
      skin["joints"].push_back(all[i]);
    }
    constexpr std::size_t kMatrixBytes = 64;
    const Json slice = {{"bufferView", ibm["bufferView"]},
                        {"byteOffset", ibm.value("byteOffset", std::size_t{0}) + first * kMatrixBytes},
                        {"componentType", ibm["componentType"]},
                        {"count", last - first + 1},
                        {"type", "MAT4"}};
    // The first skin takes over the merged accessor, so none is left unused.
    if (skins.empty()) {
      gltf["accessors"][merged["inverseBindMatrices"].get<std::size_t>()] = slice;
      skin["inverseBindMatrices"] = merged["inverseBindMatrices"];
    } else {
      gltf["accessors"].push_back(slice);
      skin["inverseBindMatrices"] = gltf["accessors"].size() - 1;
    }
    // Indices of zero weights carry no meaning: they become 0. A weighted
    // index outside the actor's joints would be a writer bug: refused.
    for (const Json& primitive : gltf["meshes"][node["mesh"].get<std::size_t>()]["primitives"]) {
      Json& joints = gltf["accessors"][primitive["attributes"]["JOINTS_0"].get<std::size_t>()];
      const Json& weights = gltf["accessors"][primitive["attributes"]["WEIGHTS_0"].get<std::size_t>()];
      // Where an accessor's tightly packed VEC4 data starts in the buffer, or
      // kNowhere when it is laid out otherwise or runs past its view.
      constexpr std::size_t kNowhere = SIZE_MAX;
      const auto start = [&](const Json& accessor, std::size_t component) {
        const Json& view = gltf["bufferViews"][accessor["bufferView"].get<std::size_t>()];
        const std::size_t offset = accessor.value("byteOffset", std::size_t{0});
        const std::size_t bytes = 4 * accessor["count"].get<std::size_t>() * component;
        const std::size_t at = view.value("byteOffset", std::size_t{0}) + offset;
        const bool fits = !view.contains("byteStride") && accessor["type"] == "VEC4" &&
                          offset + bytes <= view.value("byteLength", std::size_t{0}) &&
                          at + bytes <= buffer.size();
        return fits ? at : kNowhere;
      };
      const int type = joints["componentType"];
      const std::size_t size = type == 5121 ? 1 : type == 5123 ? 2 : 0;
      const std::size_t begin = size != 0 ? start(joints, size) : kNowhere;
      const std::size_t weight_begin = weights["componentType"] == 5126 ? start(weights, 4) : kNowhere;
      if (begin == kNowhere || weight_begin == kNowhere || weights["count"] != joints["count"])
        return bad("JOINTS_0/WEIGHTS_0 layout");
      const std::size_t count = 4 * joints["count"].get<std::size_t>();
      std::array<std::uint16_t, 4> lowest{0xffff, 0xffff, 0xffff, 0xffff}, highest{};
      for (std::size_t k = 0; k < count; ++k) {
        std::uint16_t index = 0;  // little-endian, as the file
        float weight = 0.0f;
        std::memcpy(&index, buffer.data() + begin + k * size, size);
        std::memcpy(&weight, buffer.data() + weight_begin + k * 4, 4);
        const bool own = index >= first && index <= last;
        if (weight > 0.0f && !own) return bad("'" + name + "' is weighted to another actor's joint");
        index = own ? static_cast<std::uint16_t>(index - first) : 0;
        std::memcpy(buffer.data() + begin + k * size, &index, size);
        lowest[k % 4] = std::min(lowest[k % 4], index);
        highest[k % 4] = std::max(highest[k % 4], index);
      }
      if (joints.contains("min")) joints["min"] = lowest;
      if (joints.contains("max")) joints["max"] = highest;
    }
    node["skin"] = skins.size();
    skins.push_back(skin);
  }
  gltf["skins"] = skins;
  return {};
}

// Cameras as nodes under the scene's root node (whose transform is the
// identity). No aspect ratio: viewers use their viewport's.
void add_cameras(Json& gltf, const std::vector<GltfCamera>& cameras) {
  if (cameras.empty()) return;
  Json& root = gltf["nodes"][gltf["scenes"][gltf.value("scene", 0)]["nodes"][0].get<std::size_t>()];
  for (const GltfCamera& camera : cameras) {
    gltf["cameras"].push_back({{"name", camera.name},
                               {"type", "perspective"},
                               {"perspective", {{"yfov", camera.yfov}, {"znear", 0.05}}}});
    gltf["nodes"].push_back({{"name", camera.name},
                             {"camera", gltf["cameras"].size() - 1},
                             {"rotation", camera.rotation},
                             {"translation", camera.translation}});
    root["children"].push_back(gltf["nodes"].size() - 1);
  }
}

// Every node's own transform as Eugene built it, by name (names are unique).
void restore_node_poses(Json& gltf, const std::vector<GltfNodePose>& poses) {
  std::map<std::string, const GltfNodePose*> by_name;
  for (const GltfNodePose& pose : poses) by_name[pose.name] = &pose;
  for (Json& node : gltf["nodes"]) {
    const auto found = by_name.find(node.value("name", ""));
    if (found == by_name.end()) continue;
    for (const char* key : {"matrix", "translation", "rotation", "scale"}) node.erase(key);
    const GltfNodePose& pose = *found->second;
    if (pose.translation != std::array<double, 3>{0, 0, 0}) node["translation"] = pose.translation;
    if (pose.rotation != std::array<double, 4>{0, 0, 0, 1}) node["rotation"] = pose.rotation;
  }
}

// The metadata, cameras, and no declared extension that nothing uses:
// assimp 5.2 declares KHR_materials_volume for every material and
// FB_ngon_encoding (ngons as triangle fans), which means nothing for
// triangle meshes.
void finish_json(Json& gltf, const GltfAdditions& additions) {
  gltf["asset"]["extras"] = {
      {"generator", additions.generator}, {"seed", additions.seed}, {"scene_hash", additions.scene_hash}};
  restore_node_poses(gltf, additions.node_poses);
  add_cameras(gltf, additions.cameras);
  mark_vertex_views(gltf);
  if (!gltf.contains("extensionsUsed")) return;
  std::set<std::string> used;
  collect_extensions(gltf, used);
  Json kept = Json::array();
  for (const Json& name : gltf["extensionsUsed"])
    if (name.is_string() && used.contains(name.get<std::string>())) kept.push_back(name);
  if (kept.empty()) {
    gltf.erase("extensionsUsed");
  } else {
    gltf["extensionsUsed"] = kept;
  }
}

std::uint32_t read_u32(std::string_view bytes, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, bytes.data() + at, 4);  // glTF is little-endian, as every target of Eugene
  return v;
}

void append_u32(std::string& bytes, std::uint32_t v) { bytes.append(reinterpret_cast<const char*>(&v), 4); }

constexpr std::uint32_t kGlbMagic = 0x46546C67;   // "glTF"
constexpr std::uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kBinChunk = 0x004E4942;   // "BIN\0"

// assimp 5.2 writes skin joint indices as floats, converts them to shorts in
// place and leaves the rest of that space holding uninitialised memory. No
// buffer view covers it; zeroing it makes the output deterministic.
void clear_unused(std::string& buffer, const Json& gltf) {
  std::vector<bool> used(buffer.size(), false);
  for (const Json& view : gltf.value("bufferViews", Json::array())) {
    if (view.value("buffer", 0) != 0) continue;
    const std::size_t begin = view.value("byteOffset", std::size_t{0});
    const std::size_t end = std::min(buffer.size(), begin + view.value("byteLength", std::size_t{0}));
    for (std::size_t i = begin; i < end; ++i) used[i] = true;
  }
  for (std::size_t i = 0; i < buffer.size(); ++i)
    if (!used[i]) buffer[i] = '\0';
}

// assimp 5.2 writes no asset.extras: the JSON chunk is rewritten with them.
core::Result<std::string> patch_glb(std::string_view glb, const GltfAdditions& additions,
                                    const std::string& out) {
  const auto bad = [&] {
    return core::fail(core::ErrorCode::kInternal, "assimp wrote a malformed GLB", out);
  };
  if (glb.size() < 20 || read_u32(glb, 0) != kGlbMagic || read_u32(glb, 8) != glb.size()) return bad();
  const std::size_t json_size = read_u32(glb, 12);
  if (read_u32(glb, 16) != kJsonChunk || 20 + json_size > glb.size()) return bad();
  Json gltf = Json::parse(glb.substr(20, json_size), nullptr, false);
  if (gltf.is_discarded()) return bad();
  std::string bin;
  if (const std::size_t at = 20 + json_size; at < glb.size()) {
    if (at + 8 > glb.size() || read_u32(glb, at + 4) != kBinChunk || at + 8 + read_u32(glb, at) != glb.size())
      return bad();
    bin = glb.substr(at + 8);
    clear_unused(bin, gltf);
  }
  if (auto split = split_skins(gltf, bin, out); !split) return std::unexpected(split.error());
  finish_json(gltf, additions);
  std::string json = gltf.dump();
  json.append((4 - json.size() % 4) % 4, ' ');  // chunks are 4-byte aligned, JSON padded with spaces
  std::string result;
  append_u32(result, kGlbMagic);
  append_u32(result, 2);
  append_u32(result, static_cast<std::uint32_t>(12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size())));
  append_u32(result, static_cast<std::uint32_t>(json.size()));
  append_u32(result, kJsonChunk);
  result += json;
  if (!bin.empty()) {
    append_u32(result, static_cast<std::uint32_t>(bin.size()));
    append_u32(result, kBinChunk);
    result += bin;
  }
  return result;
}

}  // namespace

core::Result<void> write_gltf_files(std::string_view main, const std::string* buffer, GltfFormat format,
                                    const GltfAdditions& additions, const fs::path& out) {
  const std::string shown = out.string();
  if (format == GltfFormat::kGlb) {
    auto glb = patch_glb(main, additions, shown);
    if (!glb) return std::unexpected(glb.error());
    return core::write_file_atomic(out, *glb);
  }
  Json gltf = Json::parse(main, nullptr, false);
  if (gltf.is_discarded() || (buffer != nullptr && gltf["buffers"].size() != 1))
    return core::fail(core::ErrorCode::kInternal, "assimp wrote an unexpected glTF layout", shown);
  finish_json(gltf, additions);
  fs::path bin;
  if (buffer != nullptr) {
    // The blob exporter names the buffer after its own placeholder path.
    bin = fs::path(out).replace_extension(".bin");
    gltf["buffers"][0]["uri"] = bin.filename().string();
    std::string bytes = *buffer;
    clear_unused(bytes, gltf);
    if (auto split = split_skins(gltf, bytes, shown); !split) return split;
    if (auto written = core::write_file_atomic(bin, bytes); !written) return written;
  }
  auto written = core::write_file_atomic(out, gltf.dump(1));
  if (!written && !bin.empty()) {
    std::error_code ignored;
    fs::remove(bin, ignored);
  }
  return written;
}

}  // namespace eugene::exporters
