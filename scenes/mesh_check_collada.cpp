// COLLADA: element nesting, declared counts, the unit and the node graph
// with its instancing (scenes/mesh_check.h).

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

#include "scenes/mesh_check_formats.h"

namespace eugene::scenes::mesh_checks {
namespace {

using core::Result;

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

}  // namespace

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

}  // namespace eugene::scenes::mesh_checks
