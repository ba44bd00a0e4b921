// glTF and GLB: the GLB header and chunks, JSON depth, and the document's
// references, sizes and node graph (scenes/mesh_check.h).

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenes/mesh_check_formats.h"

namespace eugene::scenes::mesh_checks {
namespace {

namespace fs = std::filesystem;
using core::Result;
using nlohmann::json;

// Deepest [ / { nesting outside strings, stopping once over `limit`.
int json_depth(std::string_view text, int limit) {
  int depth = 0, deepest = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size() && deepest <= limit; ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"')
      in_string = true;
    else if (c == '[' || c == '{')
      deepest = std::max(deepest, ++depth);
    else if (c == ']' || c == '}')
      --depth;
  }
  return deepest;
}

// A non-negative integer of the JSON, or -1 when it is not one.
long long natural(const json& value) {
  if (value.is_number_unsigned())
    return static_cast<long long>(std::min<std::uint64_t>(value.get<std::uint64_t>(), 1ULL << 62));
  if (value.is_number_integer() && value.get<std::int64_t>() >= 0) return value.get<std::int64_t>();
  return -1;
}

class GltfCheck {
 public:
  GltfCheck(const Check& check, const json& doc, std::size_t bin_bytes, bool glb)
      : c_(check), doc_(doc), bin_bytes_(bin_bytes), glb_(glb) {}

  Result<void> run() {
    if (!doc_.is_object()) return c_.refuse("the glTF JSON is not an object");
    for (auto step : {&GltfCheck::buffers, &GltfCheck::views, &GltfCheck::accessors, &GltfCheck::meshes,
                      &GltfCheck::nodes, &GltfCheck::others}) {
      if (auto ok = (this->*step)(); !ok) return ok;
    }
    return {};
  }

 private:
  // The array under `key` (empty when absent); an error when it is something else.
  Result<const json*> array(const json& owner, const char* key, const std::string& where) {
    static const json kEmpty = json::array();
    const auto it = owner.find(key);
    if (it == owner.end()) return &kEmpty;
    if (!it->is_array()) return c_.refuse(field(where, key) + " is not an array");
    return &*it;
  }
  // Index `key` of `owner` into a list of `count`, or -1 when absent.
  Result<long long> index(const json& owner, const char* key, std::size_t count, const std::string& where) {
    const auto it = owner.find(key);
    if (it == owner.end()) return -1;
    const long long i = natural(*it);
    if (i < 0 || static_cast<std::size_t>(i) >= count)
      return c_.refuse(field(where, key) + " " + it->dump() + " is not an index into " +
                       std::to_string(count));
    return i;
  }
  Result<long long> size(const json& owner, const char* key, long long fallback, const std::string& where) {
    const auto it = owner.find(key);
    if (it == owner.end()) return fallback;
    const long long v = natural(*it);
    if (v < 0) return c_.refuse(field(where, key) + " " + it->dump() + " is not a non-negative integer");
    return v;
  }
  static std::string at(const char* list, std::size_t i) {
    return std::string(list) + "[" + std::to_string(i) + "]";
  }
  // "where.key", or "key" at the top level.
  static std::string field(const std::string& where, const char* key) {
    return where.empty() ? key : where + "." + key;
  }

  Result<void> reference(const json& owner, const std::string& where) {
    const auto it = owner.find("uri");
    if (it == owner.end()) return {};
    if (!it->is_string()) return c_.refuse(field(where, "uri") + " is not a string");
    if (!reference_inside(it->get<std::string>()))
      return c_.refuse(field(where, "uri") + " '" + it->get<std::string>() + "' leaves the file's folder");
    return {};
  }

  Result<void> buffers() {
    auto list = array(doc_, "buffers", "");
    if (!list) return std::unexpected(list.error());
    for (std::size_t i = 0; i < (*list)->size(); ++i) {
      const json& b = (**list)[i];
      const std::string where = at("buffers", i);
      if (!b.is_object()) return c_.refuse(where + " is not an object");
      auto length = size(b, "byteLength", -1, where);
      if (!length) return std::unexpected(length.error());
      if (*length < 0) return c_.refuse(field(where, "byteLength") + " is missing");
      if (auto ok = reference(b, where); !ok) return ok;
      std::size_t available = 0;
      if (const auto uri = b.find("uri"); uri == b.end()) {
        if (!glb_ || i != 0) return c_.refuse(where + " has no uri and is not the GLB's binary chunk");
        available = bin_bytes_;
      } else if (const std::string text = uri->get<std::string>(); text.starts_with("data:")) {
        const std::size_t comma = text.find(',');
        available = comma == std::string::npos ? 0 : (text.size() - comma - 1) / 4 * 3;
      } else {
        std::error_code ec;
        const fs::path file = c_.path.parent_path() / text;
        if (!fs::is_regular_file(file, ec))
          return c_.refuse(field(where, "uri") + " '" + text + "' is not a file");
        available = static_cast<std::size_t>(fs::file_size(file, ec));
      }
      if (static_cast<std::size_t>(*length) > available)
        return c_.refuse(field(where, "byteLength") + " " + std::to_string(*length) + " is more than its " +
                         std::to_string(available) + " bytes of data");
      buffer_bytes_.push_back(static_cast<std::size_t>(*length));
    }
    return {};
  }

  Result<void> views() {
    auto list = array(doc_, "bufferViews", "");
    if (!list) return std::unexpected(list.error());
    for (std::size_t i = 0; i < (*list)->size(); ++i) {
      const json& v = (**list)[i];
      const std::string where = at("bufferViews", i);
      if (!v.is_object()) return c_.refuse(where + " is not an object");
      auto buffer = index(v, "buffer", buffer_bytes_.size(), where);
      auto offset = size(v, "byteOffset", 0, where);
      auto length = size(v, "byteLength", -1, where);
      auto stride = size(v, "byteStride", 0, where);
      for (const auto* r : {&buffer, &offset, &length, &stride})
        if (!*r) return std::unexpected(r->error());
      if (*buffer < 0 || *length < 0) return c_.refuse(where + " needs buffer and byteLength");
      if (*stride != 0 && (*stride < 4 || *stride > 252))
        return c_.refuse(field(where, "byteStride") + " is outside 4 .. 252");
      if (static_cast<unsigned long long>(*offset) + static_cast<unsigned long long>(*length) >
          buffer_bytes_[static_cast<std::size_t>(*buffer)])
        return c_.refuse(where + " runs past the end of its buffer");
      views_.push_back({static_cast<std::size_t>(*length), static_cast<std::size_t>(*stride)});
    }
    return {};
  }

  Result<void> accessors() {
    static const std::map<int, int> kComponent{{5120, 1}, {5121, 1}, {5122, 2},
                                               {5123, 2}, {5125, 4}, {5126, 4}};
    static const std::map<std::string, int> kType{{"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4},
                                                  {"MAT2", 4},   {"MAT3", 9}, {"MAT4", 16}};
    auto list = array(doc_, "accessors", "");
    if (!list) return std::unexpected(list.error());
    for (std::size_t i = 0; i < (*list)->size(); ++i) {
      const json& a = (**list)[i];
      const std::string where = at("accessors", i);
      if (!a.is_object()) return c_.refuse(where + " is not an object");
      if (a.contains("sparse")) return c_.refuse(where + " is sparse, which the mesh import does not take");
      auto count = size(a, "count", -1, where);
      if (!count) return std::unexpected(count.error());
      if (*count < 1) return c_.refuse(field(where, "count") + " must be at least 1");
      const auto component = a.find("componentType");
      const auto type = a.find("type");
      if (component == a.end() || !component->is_number_integer() ||
          !kComponent.contains(component->get<int>()) || type == a.end() || !type->is_string() ||
          !kType.contains(type->get<std::string>()))
        return c_.refuse(where + " has no valid componentType and type");
      const std::size_t element = static_cast<std::size_t>(kComponent.at(component->get<int>())) *
                                  static_cast<std::size_t>(kType.at(type->get<std::string>()));
      auto view = index(a, "bufferView", views_.size(), where);
      auto offset = size(a, "byteOffset", 0, where);
      if (!view) return std::unexpected(view.error());
      if (!offset) return std::unexpected(offset.error());
      const auto n = static_cast<unsigned long long>(*count);
      if (*view < 0) {
        // All zeros, allocated by the reader: as large as any real data may be.
        if (n > c_.limits.max_triangles * 3 * 64 / element)
          return c_.refuse(where + " declares " + std::to_string(n) + " elements without data");
      } else {
        const View& v = views_[static_cast<std::size_t>(*view)];
        const unsigned long long stride = v.stride != 0 ? v.stride : element;
        // n and offset ≤ length first, so that the sum below stays far from overflow.
        if (n > v.length || static_cast<unsigned long long>(*offset) > v.length ||
            static_cast<unsigned long long>(*offset) + stride * (n - 1) + element > v.length)
          return c_.refuse(where + " declares " + std::to_string(n) +
                           " elements, more than its bufferView holds");
      }
      counts_.push_back(static_cast<std::size_t>(n));
    }
    return {};
  }

  Result<void> meshes() {
    auto list = array(doc_, "meshes", "");
    if (!list) return std::unexpected(list.error());
    unsigned long long all_triangles = 0;
    for (std::size_t m = 0; m < (*list)->size(); ++m) {
      const json& mesh = (**list)[m];
      const std::string where = at("meshes", m);
      if (!mesh.is_object()) return c_.refuse(where + " is not an object");
      auto primitives = array(mesh, "primitives", where);
      if (!primitives) return std::unexpected(primitives.error());
      unsigned long long triangles = 0;
      for (const json& p : **primitives) {
        if (!p.is_object() || !p.contains("attributes") || !p["attributes"].is_object())
          return c_.refuse(field(where, "primitives") + ": a primitive without attributes");
        for (const auto& [name, value] : p["attributes"].items()) {
          const long long a = natural(value);
          if (a < 0 || static_cast<std::size_t>(a) >= counts_.size())
            return c_.refuse(field(where, "attributes") + "." + name + " is not an accessor index");
        }
        auto indices = index(p, "indices", counts_.size(), where);
        if (!indices) return std::unexpected(indices.error());
        auto mode = size(p, "mode", 4, where);
        if (!mode) return std::unexpected(mode.error());
        const auto position = p["attributes"].find("POSITION");
        const long long source = *indices >= 0                       ? *indices
                                 : position != p["attributes"].end() ? natural(*position)
                                                                     : -1;
        const unsigned long long n = source >= 0 ? counts_[static_cast<std::size_t>(source)] : 0;
        if (*mode == 4)
          triangles += n / 3;
        else if (*mode == 5 || *mode == 6)
          triangles += n > 2 ? n - 2 : 0;
      }
      mesh_triangles_.push_back(triangles);
      // The importer reads every mesh, whether a node places it or not.
      all_triangles += triangles;
      if (all_triangles > c_.limits.max_triangles)
        return c_.refuse("its meshes hold " + std::to_string(all_triangles) +
                         " triangles, over the limit of " + std::to_string(c_.limits.max_triangles));
    }
    return {};
  }

  Result<void> nodes() {
    auto list = array(doc_, "nodes", "");
    if (!list) return std::unexpected(list.error());
    const std::size_t count = (*list)->size();
    if (count > c_.limits.max_nodes)
      return c_.refuse(std::to_string(count) + " nodes, over the limit of " +
                       std::to_string(c_.limits.max_nodes));
    std::vector<long long> parent(count, -1);
    unsigned long long triangles = 0;
    for (std::size_t n = 0; n < count; ++n) {
      const json& node = (**list)[n];
      const std::string where = at("nodes", n);
      if (!node.is_object()) return c_.refuse(where + " is not an object");
      auto mesh = index(node, "mesh", mesh_triangles_.size(), where);
      if (!mesh) return std::unexpected(mesh.error());
      if (*mesh >= 0) triangles += mesh_triangles_[static_cast<std::size_t>(*mesh)];
      auto children = array(node, "children", where);
      if (!children) return std::unexpected(children.error());
      for (const json& child : **children) {
        const long long c = natural(child);
        if (c < 0 || static_cast<std::size_t>(c) >= count)
          return c_.refuse(field(where, "children") + ": " + child.dump() + " is not a node index");
        if (parent[static_cast<std::size_t>(c)] >= 0 || static_cast<std::size_t>(c) == n)
          return c_.refuse("node " + std::to_string(c) + " has two parents or is its own child");
        parent[static_cast<std::size_t>(c)] = static_cast<long long>(n);
      }
    }
    if (triangles > c_.limits.max_triangles)
      return c_.refuse("its node instances expand to " + std::to_string(triangles) +
                       " triangles, over the limit of " + std::to_string(c_.limits.max_triangles));
    // One parent each: a node is in a cycle, or too deep, when its chain of
    // parents is longer than the limit. Depths are memoised so the walk is linear.
    std::vector<int> depth(count, 0);
    for (std::size_t n = 0; n < count; ++n) {
      std::vector<std::size_t> chain;
      long long at_node = static_cast<long long>(n);
      while (at_node >= 0 && depth[static_cast<std::size_t>(at_node)] == 0) {
        chain.push_back(static_cast<std::size_t>(at_node));
        if (chain.size() > static_cast<std::size_t>(c_.limits.max_node_depth))
          return c_.refuse("its node hierarchy is deeper than " + std::to_string(c_.limits.max_node_depth) +
                           " levels or has a cycle");
        at_node = parent[static_cast<std::size_t>(at_node)];
      }
      int d = at_node >= 0 ? depth[static_cast<std::size_t>(at_node)] : 0;
      for (auto it = chain.rbegin(); it != chain.rend(); ++it) depth[*it] = ++d;
      if (d > c_.limits.max_node_depth)
        return c_.refuse("its node hierarchy is deeper than " + std::to_string(c_.limits.max_node_depth) +
                         " levels");
    }
    node_count_ = count;
    return {};
  }

  Result<void> others() {
    auto scenes = array(doc_, "scenes", "");
    if (!scenes) return std::unexpected(scenes.error());
    for (std::size_t s = 0; s < (*scenes)->size(); ++s) {
      auto roots = array((**scenes)[s], "nodes", at("scenes", s));
      if (!roots) return std::unexpected(roots.error());
      for (const json& r : **roots)
        if (natural(r) < 0 || static_cast<std::size_t>(natural(r)) >= node_count_)
          return c_.refuse(field(at("scenes", s), "nodes") + ": " + r.dump() + " is not a node index");
    }
    if (auto scene = index(doc_, "scene", (*scenes)->size(), ""); !scene)
      return std::unexpected(scene.error());
    auto images = array(doc_, "images", "");
    if (!images) return std::unexpected(images.error());
    for (std::size_t i = 0; i < (*images)->size(); ++i) {
      if (!(**images)[i].is_object()) return c_.refuse(at("images", i) + " is not an object");
      if (auto ok = reference((**images)[i], at("images", i)); !ok) return ok;
      if (auto view = index((**images)[i], "bufferView", views_.size(), at("images", i)); !view)
        return std::unexpected(view.error());
    }
    auto skins = array(doc_, "skins", "");
    if (!skins) return std::unexpected(skins.error());
    for (std::size_t s = 0; s < (*skins)->size(); ++s) {
      const json& skin = (**skins)[s];
      auto joints = array(skin, "joints", at("skins", s));
      if (!joints) return std::unexpected(joints.error());
      for (const json& j : **joints)
        if (natural(j) < 0 || static_cast<std::size_t>(natural(j)) >= node_count_)
          return c_.refuse(field(at("skins", s), "joints") + ": " + j.dump() + " is not a node index");
      for (const char* key : {"skeleton"})
        if (auto i = index(skin, key, node_count_, at("skins", s)); !i) return std::unexpected(i.error());
      if (auto i = index(skin, "inverseBindMatrices", counts_.size(), at("skins", s)); !i)
        return std::unexpected(i.error());
    }
    auto animations = array(doc_, "animations", "");
    if (!animations) return std::unexpected(animations.error());
    for (std::size_t a = 0; a < (*animations)->size(); ++a) {
      const std::string where = at("animations", a);
      auto samplers = array((**animations)[a], "samplers", where);
      if (!samplers) return std::unexpected(samplers.error());
      for (const json& sampler : **samplers) {
        for (const char* key : {"input", "output"})
          if (auto i = index(sampler, key, counts_.size(), field(where, "samplers[]")); !i)
            return std::unexpected(i.error());
      }
      auto channels = array((**animations)[a], "channels", where);
      if (!channels) return std::unexpected(channels.error());
      for (const json& channel : **channels) {
        if (auto i = index(channel, "sampler", (*samplers)->size(), field(where, "channels[]")); !i)
          return std::unexpected(i.error());
        if (const auto target = channel.find("target"); target != channel.end())
          if (auto i = index(*target, "node", node_count_, field(where, "channels[].target")); !i)
            return std::unexpected(i.error());
      }
    }
    return {};
  }

  struct View {
    std::size_t length = 0, stride = 0;
  };
  const Check& c_;
  const json& doc_;
  std::size_t bin_bytes_;
  bool glb_;
  std::vector<std::size_t> buffer_bytes_;
  std::vector<View> views_;
  std::vector<std::size_t> counts_;  // per accessor
  std::vector<unsigned long long> mesh_triangles_;
  std::size_t node_count_ = 0;
};

// asset.version "1.0" (or, as early exporters wrote it, the number 1).
bool gltf_version_1(const json& doc) {
  if (!doc.is_object() || !doc.contains("asset") || !doc["asset"].is_object()) return false;
  const json& version = doc["asset"].value("version", json());
  return (version.is_string() && version.get<std::string>().starts_with("1")) ||
         (version.is_number() && version.get<double>() < 2.0);
}

// glTF 1.0 (.gltf only: assimp has no reader for its binary form) keys its
// lists by id: the references that leave the folder and the node graph.
Result<void> check_gltf1(const Check& c, const json& doc) {
  for (const char* list : {"buffers", "images", "shaders"}) {
    if (!doc.contains(list)) continue;
    if (!doc[list].is_object()) return c.refuse(std::string(list) + " is not an object (glTF 1.0)");
    for (const auto& [id, item] : doc[list].items()) {
      if (!item.is_object()) return c.refuse(std::string(list) + "." + id + " is not an object");
      if (const auto uri = item.find("uri"); uri != item.end()) {
        if (!uri->is_string() || !reference_inside(uri->get<std::string>()))
          return c.refuse(std::string(list) + "." + id + ".uri leaves the file's folder");
      }
    }
  }
  if (!doc.contains("nodes")) return {};
  if (!doc["nodes"].is_object()) return c.refuse("nodes is not an object (glTF 1.0)");
  const json& nodes = doc["nodes"];
  if (nodes.size() > c.limits.max_nodes)
    return c.refuse(std::to_string(nodes.size()) + " nodes, over the limit of " +
                    std::to_string(c.limits.max_nodes));
  std::map<std::string, std::string> parent;
  for (const auto& [id, node] : nodes.items()) {
    if (!node.is_object()) return c.refuse("nodes." + id + " is not an object");
    const auto children = node.find("children");
    if (children == node.end()) continue;
    if (!children->is_array()) return c.refuse("nodes." + id + ".children is not an array");
    for (const json& child : *children) {
      if (!child.is_string() || !nodes.contains(child.get<std::string>()))
        return c.refuse("nodes." + id + ".children: " + child.dump() + " is not a node");
      if (!parent.emplace(child.get<std::string>(), id).second || child.get<std::string>() == id)
        return c.refuse("node '" + child.get<std::string>() + "' has two parents or is its own child");
    }
  }
  for (const auto& [id, node] : nodes.items()) {
    std::string at = id;
    for (int depth = 0; parent.contains(at); ++depth) {
      if (depth > c.limits.max_node_depth)
        return c.refuse("its node hierarchy is deeper than " + std::to_string(c.limits.max_node_depth) +
                        " levels or has a cycle");
      at = parent.at(at);
    }
  }
  return {};
}

}  // namespace

Result<void> check_gltf(const Check& c, std::string_view bytes, bool glb) {
  std::string_view text = bytes;
  std::size_t bin_bytes = 0;
  if (glb) {
    if (bytes.size() < 20) return c.refuse("shorter than a GLB header");
    if (bytes.substr(0, 4) != "glTF") return c.refuse("no GLB magic");
    if (u32_at(bytes, 4) != 2) return c.refuse("GLB version " + std::to_string(u32_at(bytes, 4)) + ", not 2");
    if (u32_at(bytes, 8) != bytes.size())
      return c.refuse("the GLB header says " + std::to_string(u32_at(bytes, 8)) + " bytes, the file has " +
                      std::to_string(bytes.size()));
    std::size_t offset = 12;
    for (int chunk = 0; offset + 8 <= bytes.size(); ++chunk) {
      const std::size_t length = u32_at(bytes, offset);
      const std::uint32_t type = u32_at(bytes, offset + 4);
      if (length > bytes.size() - offset - 8)
        return c.refuse("a GLB chunk declares " + std::to_string(length) + " bytes, only " +
                        std::to_string(bytes.size() - offset - 8) + " follow");
      if (chunk == 0 && type != 0x4E4F534Au) return c.refuse("the first GLB chunk is not JSON");
      if (chunk == 0) text = bytes.substr(offset + 8, length);
      if (chunk == 1 && type == 0x004E4942u) bin_bytes = length;
      offset += 8 + length;
    }
    if (offset != bytes.size()) return c.refuse("trailing bytes after the last GLB chunk");
  }
  if (json_depth(text, c.limits.max_json_nesting) > c.limits.max_json_nesting)
    return c.refuse("its JSON nests deeper than " + std::to_string(c.limits.max_json_nesting) + " levels");
  const json doc = json::parse(text, nullptr, false);
  if (doc.is_discarded()) return c.refuse("its JSON does not parse");
  if (gltf_version_1(doc)) return check_gltf1(c, doc);
  return GltfCheck(c, doc, bin_bytes, glb).run();
}

}  // namespace eugene::scenes::mesh_checks
