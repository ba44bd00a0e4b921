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

#include "scenes/mesh_check_formats.h"

namespace eugene::scenes {
namespace mesh_checks {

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

}  // namespace mesh_checks

namespace {

namespace fs = std::filesystem;
using core::Result;
using mesh_checks::Check;
using mesh_checks::lower;
using mesh_checks::u32_at;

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
  if (extension == ".glb") return mesh_checks::check_gltf(check, bytes, true);
  if (extension == ".gltf") return mesh_checks::check_gltf(check, bytes, false);
  if (extension == ".dae") return mesh_checks::check_collada(check, bytes);
  if (extension == ".ply") return check_ply(check, bytes);
  if (extension == ".stl") return check_stl(check, bytes);
  return {};
}

}  // namespace eugene::scenes