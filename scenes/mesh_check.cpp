#include "scenes/mesh_check.h"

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

namespace eugene::scenes {
namespace {

namespace fs = std::filesystem;
using core::Result;
using nlohmann::json;

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::uint32_t u32_at(std::string_view bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= std::uint32_t{static_cast<unsigned char>(bytes[at + i])} << (8 * i);
  return v;
}

// A checker for one file: `refuse` makes the error naming it.
struct Check {
  const fs::path& path;
  const MeshCheckLimits& limits;
  std::size_t file_bytes;

  std::unexpected<core::Error> refuse(const std::string& reason) const {
    return core::bad_input(path.string(), 0, reason);
  }
};

// ---- glTF ----------------------------------------------------------------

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
        if (n * element > c_.limits.max_triangles * 3 * 64)
          return c_.refuse(where + " declares " + std::to_string(n) + " elements without data");
      } else {
        const View& v = views_[static_cast<std::size_t>(*view)];
        const unsigned long long stride = v.stride != 0 ? v.stride : element;
        if (static_cast<unsigned long long>(*offset) + stride * (n - 1) + element > v.length)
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

// ---- COLLADA -------------------------------------------------------------

struct XmlNode {
  std::string id;
  std::vector<std::size_t> children;   // nested nodes
  std::vector<std::string> instances;  // <instance_node url="#id">
};

// The value of attribute `name` in a start tag's text, when there is one.
std::optional<std::string> attribute(std::string_view tag, std::string_view name) {
  std::size_t at = 0;
  while ((at = tag.find(name, at)) != std::string_view::npos) {
    const bool starts = at > 0 && std::isspace(static_cast<unsigned char>(tag[at - 1]));
    std::size_t i = at + name.size();
    while (i < tag.size() && std::isspace(static_cast<unsigned char>(tag[i]))) ++i;
    if (starts && i < tag.size() && tag[i] == '=') {
      ++i;
      while (i < tag.size() && std::isspace(static_cast<unsigned char>(tag[i]))) ++i;
      if (i < tag.size() && (tag[i] == '"' || tag[i] == '\'')) {
        const std::size_t end = tag.find(tag[i], i + 1);
        if (end != std::string_view::npos) return std::string(tag.substr(i + 1, end - i - 1));
      }
      return std::nullopt;
    }
    at += name.size();
  }
  return std::nullopt;
}

Result<void> check_collada(const Check& c, std::string_view xml) {
  if (xml.starts_with("\xff\xfe") || xml.starts_with("\xfe\xff"))
    return c.refuse("UTF-16 XML is not read: save the file as UTF-8");
  std::vector<XmlNode> nodes;
  std::vector<long long> open;  // per open element: its node index, or -1
  const auto innermost = [&]() -> long long {
    for (auto it = open.rbegin(); it != open.rend(); ++it)
      if (*it >= 0) return *it;
    return -1;
  };
  std::size_t pos = 0;
  while ((pos = xml.find('<', pos)) != std::string_view::npos) {
    const std::string_view rest = xml.substr(pos);
    const auto skip_to = [&](std::string_view end) -> bool {
      const std::size_t found = xml.find(end, pos);
      if (found == std::string_view::npos) return false;
      pos = found + end.size();
      return true;
    };
    if (rest.starts_with("<!--")) {
      if (!skip_to("-->")) return c.refuse("an XML comment is not closed");
      continue;
    }
    if (rest.starts_with("<![CDATA[")) {
      if (!skip_to("]]>")) return c.refuse("a CDATA section is not closed");
      continue;
    }
    if (rest.starts_with("<!")) return c.refuse("XML declarations (DTD, entities) are not allowed");
    if (rest.starts_with("<?")) {
      if (!skip_to("?>")) return c.refuse("an XML processing instruction is not closed");
      continue;
    }
    // A tag: its end is the first '>' outside quotes.
    std::size_t end = pos + 1;
    char quote = 0;
    for (; end < xml.size(); ++end) {
      if (quote != 0) {
        if (xml[end] == quote) quote = 0;
      } else if (xml[end] == '"' || xml[end] == '\'') {
        quote = xml[end];
      } else if (xml[end] == '>') {
        break;
      }
    }
    if (end >= xml.size()) return c.refuse("an XML tag is not closed");
    const std::string_view tag = xml.substr(pos + 1, end - pos - 1);
    pos = end + 1;
    if (tag.starts_with("/")) {
      if (open.empty()) return c.refuse("an XML closing tag without its opening tag");
      open.pop_back();
      continue;
    }
    const bool self_closing = tag.ends_with("/");
    std::size_t name_end = 0;
    while (name_end < tag.size() && !std::isspace(static_cast<unsigned char>(tag[name_end])) &&
           tag[name_end] != '/')
      ++name_end;
    const std::string name(tag.substr(0, name_end));
    for (const char* key : {"count", "stride"}) {
      const auto value = attribute(tag, key);
      if (!value) continue;
      unsigned long long n = 0;
      const auto [p, ec] = std::from_chars(value->data(), value->data() + value->size(), n);
      if (ec != std::errc{} || p != value->data() + value->size() || n > c.file_bytes)
        return c.refuse("<" + name + " " + key + "=\"" + *value + "\"> is not a count this file can hold");
    }
    if (name == "unit") {
      if (const auto meter = attribute(tag, "meter")) {
        // Tools in comma-decimal locales write "0,01"; assimp reads it as 0.01.
        std::string text = *meter;
        std::replace(text.begin(), text.end(), ',', '.');
        double m = 0.0;
        const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), m);
        if (ec != std::errc{} || p != text.data() + text.size() || !std::isfinite(m) || !(m > 0.0) || m > 1e6)
          return c.refuse("<unit meter=\"" + *meter + "\"> is not a positive length of at most 1e6 m");
      }
    }
    long long index = -1;
    if (name == "node") {
      index = static_cast<long long>(nodes.size());
      if (const long long parent = innermost(); parent >= 0)
        nodes[static_cast<std::size_t>(parent)].children.push_back(nodes.size());
      nodes.push_back({attribute(tag, "id").value_or(""), {}, {}});
      if (nodes.size() > c.limits.max_nodes)
        return c.refuse("more than " + std::to_string(c.limits.max_nodes) + " nodes");
    } else if (name == "instance_node") {
      const long long owner = innermost();
      const std::string url = attribute(tag, "url").value_or("");
      if (owner >= 0 && url.starts_with("#"))
        nodes[static_cast<std::size_t>(owner)].instances.push_back(url.substr(1));
    }
    if (!self_closing) {
      open.push_back(index);
      if (open.size() > static_cast<std::size_t>(c.limits.max_xml_nesting))
        return c.refuse("its XML nests deeper than " + std::to_string(c.limits.max_xml_nesting) +
                        " elements");
    }
  }

  // The node graph with instancing: no cycle, bounded depth and expansion.
  std::map<std::string, std::size_t> by_id;
  for (std::size_t n = 0; n < nodes.size(); ++n)
    if (!nodes[n].id.empty()) by_id.emplace(nodes[n].id, n);
  std::vector<std::vector<std::size_t>> edges(nodes.size());
  std::vector<bool> has_parent(nodes.size(), false);
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    edges[n] = nodes[n].children;
    for (std::size_t child : nodes[n].children) has_parent[child] = true;
    for (const std::string& id : nodes[n].instances)
      if (const auto it = by_id.find(id); it != by_id.end()) edges[n].push_back(it->second);
  }
  // Iterative depth-first search: 0 unseen, 1 on the stack, 2 done.
  std::vector<int> state(nodes.size(), 0);
  std::vector<unsigned long long> expanded(nodes.size(), 0);
  std::vector<int> depth(nodes.size(), 0);
  const unsigned long long cap = c.limits.max_nodes;
  for (std::size_t root = 0; root < nodes.size(); ++root) {
    if (state[root] != 0) continue;
    std::vector<std::pair<std::size_t, std::size_t>> stack{{root, 0}};
    state[root] = 1;
    while (!stack.empty()) {
      auto& [n, next] = stack.back();
      if (next < edges[n].size()) {
        const std::size_t m = edges[n][next++];
        if (state[m] == 1)
          return c.refuse("its nodes instance themselves (a cycle through node '" + nodes[m].id + "')");
        if (state[m] == 0) {
          state[m] = 1;
          stack.emplace_back(m, 0);
        }
        continue;
      }
      unsigned long long total = 1;
      int deepest = 0;
      for (std::size_t m : edges[n]) {
        total = std::min(cap + 1, total + expanded[m]);
        deepest = std::max(deepest, depth[m]);
      }
      expanded[n] = total;
      depth[n] = deepest + 1;
      if (depth[n] > c.limits.max_node_depth)
        return c.refuse("its node hierarchy, instances included, is deeper than " +
                        std::to_string(c.limits.max_node_depth) + " levels");
      state[n] = 2;
      stack.pop_back();
    }
  }
  unsigned long long total = 0;
  for (std::size_t n = 0; n < nodes.size(); ++n)
    if (!has_parent[n]) total = std::min(cap + 1, total + expanded[n]);
  if (total > cap)
    return c.refuse("its node instances expand to more than " + std::to_string(cap) + " nodes");
  return {};
}

// ---- PLY and STL ---------------------------------------------------------

Result<void> check_ply(const Check& c, std::string_view bytes) {
  if (!bytes.starts_with("ply\n") && !bytes.starts_with("ply\r\n")) return c.refuse("no PLY magic");
  const std::size_t header_end = bytes.substr(0, c.limits.max_header_bytes).find("end_header");
  if (header_end == std::string_view::npos)
    return c.refuse("no end_header in the first " + std::to_string(c.limits.max_header_bytes) + " bytes");
  std::size_t body = bytes.find('\n', header_end);
  if (body == std::string_view::npos) return c.refuse("nothing after end_header");
  ++body;
  static const std::map<std::string, int> kSize{{"char", 1},  {"int8", 1},    {"uchar", 1},  {"uint8", 1},
                                                {"short", 2}, {"int16", 2},   {"ushort", 2}, {"uint16", 2},
                                                {"int", 4},   {"int32", 4},   {"uint", 4},   {"uint32", 4},
                                                {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  bool ascii = true;
  unsigned long long needed = 0, count = 0, element_bytes = 0, properties = 0;
  const auto close_element = [&] {
    const unsigned long long per = ascii ? 2 * std::max<unsigned long long>(properties, 1) : element_bytes;
    needed = count > 0 && per > (~0ULL - needed) / count ? ~0ULL : needed + count * per;
  };
  bool in_element = false;
  std::string_view header = bytes.substr(0, header_end);
  std::size_t line_start = 0;
  while (line_start < header.size()) {
    std::size_t line_end = header.find('\n', line_start);
    if (line_end == std::string_view::npos) line_end = header.size();
    std::vector<std::string> words;
    std::string word;
    for (std::size_t i = line_start; i <= line_end && i <= header.size(); ++i) {
      const char ch = i < header.size() ? header[i] : ' ';
      if (std::isspace(static_cast<unsigned char>(ch))) {
        if (!word.empty()) words.push_back(word), word.clear();
      } else {
        word += ch;
      }
    }
    line_start = line_end + 1;
    if (words.empty()) continue;
    if (words[0] == "format" && words.size() >= 2) {
      if (words[1] != "ascii" && words[1] != "binary_little_endian" && words[1] != "binary_big_endian")
        return c.refuse("PLY format '" + words[1] + "' is unknown");
      ascii = words[1] == "ascii";
    } else if (words[0] == "element") {
      if (in_element) close_element();
      if (words.size() != 3) return c.refuse("a PLY element line is not 'element NAME COUNT'");
      const auto [p, ec] = std::from_chars(words[2].data(), words[2].data() + words[2].size(), count);
      if (ec != std::errc{} || p != words[2].data() + words[2].size())
        return c.refuse("PLY element '" + words[1] + "' count '" + words[2] +
                        "' is not a non-negative integer");
      in_element = true, element_bytes = 0, properties = 0;
    } else if (words[0] == "property") {
      const bool list = words.size() >= 2 && words[1] == "list";
      const std::string& type = words.size() >= 2 ? words[list ? 2 : 1] : words[0];
      if (words.size() < (list ? 5u : 3u) || !kSize.contains(type) || (list && !kSize.contains(words[3])))
        return c.refuse("a PLY property line is not understood");
      element_bytes += static_cast<unsigned long long>(kSize.at(type));
      ++properties;
    }
  }
  if (in_element) close_element();
  const std::size_t available = bytes.size() - body;
  if (needed > available)
    return c.refuse("its PLY header declares elements needing at least " + std::to_string(needed) +
                    " bytes, only " + std::to_string(available) + " follow");
  return {};
}

Result<void> check_stl(const Check& c, std::string_view bytes) {
  if (bytes.size() >= 84 && 84 + 50ULL * u32_at(bytes, 80) == bytes.size()) return {};
  const std::size_t first = bytes.find_first_not_of(" \t\r\n");
  if (first != std::string_view::npos && lower(std::string(bytes.substr(first, 5))) == "solid") return {};
  if (bytes.size() < 84) return c.refuse("neither ASCII STL nor a binary STL header");
  return c.refuse("binary STL declares " + std::to_string(u32_at(bytes, 80)) + " triangles (" +
                  std::to_string(84 + 50ULL * u32_at(bytes, 80)) + " bytes), the file has " +
                  std::to_string(bytes.size()));
}

}  // namespace

bool reference_inside(std::string_view reference) {
  if (reference.starts_with("data:")) return true;
  // Percent-escapes first: "%2e%2e/" is "../" to a reader that decodes them.
  std::string decoded;
  for (std::size_t i = 0; i < reference.size(); ++i) {
    if (reference[i] == '%' && i + 2 < reference.size() + 0 &&
        std::isxdigit(static_cast<unsigned char>(reference[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(reference[i + 2]))) {
      decoded += static_cast<char>(std::stoi(std::string(reference.substr(i + 1, 2)), nullptr, 16));
      i += 2;
    } else {
      decoded += reference[i];
    }
  }
  if (decoded.empty() || decoded.find('\0') != std::string::npos ||
      decoded.find("://") != std::string::npos || decoded.front() == '/' || decoded.front() == '\\' ||
      (decoded.size() > 1 && decoded[1] == ':'))
    return false;
  int depth = 0;
  std::size_t start = 0;
  while (start <= decoded.size()) {
    std::size_t end = decoded.find_first_of("/\\", start);
    if (end == std::string::npos) end = decoded.size();
    const std::string_view part = std::string_view(decoded).substr(start, end - start);
    if (part == "..") {
      if (--depth < 0) return false;
    } else if (!part.empty() && part != ".") {
      ++depth;
    }
    start = end + 1;
  }
  return true;
}

core::Result<void> check_mesh_file(const fs::path& path, std::string_view bytes,
                                   const MeshCheckLimits& limits) {
  const Check check{path, limits, bytes.size()};
  if (bytes.empty()) return check.refuse("the file is empty");
  const std::string extension = lower(path.extension().string());
  if (extension == ".glb") return check_gltf(check, bytes, true);
  if (extension == ".gltf") return check_gltf(check, bytes, false);
  if (extension == ".dae") return check_collada(check, bytes);
  if (extension == ".ply") return check_ply(check, bytes);
  if (extension == ".stl") return check_stl(check, bytes);
  return {};
}

}  // namespace eugene::scenes
