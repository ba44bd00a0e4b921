#include "scenes/yaml_fields.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>

namespace eugene::scenes {

int line_of(const YAML::Node& node) { return node.Mark().line + 1; }

std::unexpected<core::Error> key_error(const YamlContext& context, const YAML::Node& node,
                                       const std::string& key, const std::string& reason) {
  return core::bad_input(context.file, node.IsDefined() ? line_of(node) : 0, key + ": " + reason);
}

core::Result<double> scalar_number(const YamlContext& context, const YAML::Node& node,
                                   const std::string& key) {
  if (!node.IsScalar()) return key_error(context, node, key, "expected a number");
  const std::string& text = node.Scalar();
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec == std::errc::result_out_of_range)
    return key_error(context, node, key, "'" + text + "' is out of range");
  if (ec != std::errc() || end != text.data() + text.size()) {
    return key_error(context, node, key, "expected a number, got '" + text + "'");
  }
  if (!std::isfinite(value)) return key_error(context, node, key, "'" + text + "' is not finite");
  return value;
}

std::string text_problem(const std::string& text) {
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f) return "holds a control character (byte " + std::to_string(c) + ")";
    // Lead byte: how many continuation bytes follow, and the smallest code
    // point it may encode (longer forms of smaller ones are invalid).
    int more = 0;
    std::uint32_t code = 0, least = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xe0) == 0xc0) {
      more = 1, code = c & 0x1f, least = 0x80;
    } else if ((c & 0xf0) == 0xe0) {
      more = 2, code = c & 0x0f, least = 0x800;
    } else if ((c & 0xf8) == 0xf0) {
      more = 3, code = c & 0x07, least = 0x10000;
    } else {
      return "is not valid UTF-8";
    }
    if (i + more >= text.size()) return "is not valid UTF-8";
    for (int k = 1; k <= more; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      if ((next & 0xc0) != 0x80) return "is not valid UTF-8";
      code = (code << 6) | (next & 0x3f);
    }
    if (code < least || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff)) return "is not valid UTF-8";
    i += static_cast<std::size_t>(more) + 1;
  }
  return {};
}

namespace {

std::string bound(double value, const char* unit) {
  char text[64];
  std::snprintf(text, sizeof text, "%g%s", value, unit);
  return text;
}

}  // namespace

// Const access: yaml-cpp's non-const operator[] may insert the key it looks for.
YAML::Node Fields::lookup(const std::string& key) const {
  const YAML::Node& map = map_;
  return map[key];
}

Fields::Fields(const YamlContext& context, YAML::Node map, std::string path)
    : context_(&context), map_(std::move(map)), path_(std::move(path)) {}

core::Result<Fields> Fields::of(const YamlContext& context, const YAML::Node& node, std::string path) {
  if (!node.IsMap())
    return key_error(context, node, path.empty() ? "(top level)" : path, "expected a mapping");
  return Fields(context, node, std::move(path));
}

bool Fields::has(const std::string& key) const { return static_cast<bool>(lookup(key)); }

YAML::Node Fields::node(const std::string& key) const { return lookup(key); }

std::string Fields::path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

std::unexpected<core::Error> Fields::error(const std::string& key, const std::string& reason) const {
  const YAML::Node value = lookup(key);
  return key_error(*context_, value ? value : map_, path(key), reason);
}

YAML::Node Fields::take(const std::string& key) {
  read_.insert(key);
  return lookup(key);
}

core::Result<std::string> Fields::text(const std::string& key, std::optional<std::string> fallback) {
  const YAML::Node value = take(key);
  if (!value) {
    if (fallback) return *fallback;
    return error(key, "missing required field");
  }
  if (!value.IsScalar()) return error(key, "expected a string");
  if (const std::string why = text_problem(value.Scalar()); !why.empty()) return error(key, why);
  return value.Scalar();
}

namespace {

core::Result<double> in_range(const YamlContext& context, const YAML::Node& node, const std::string& key,
                              const Range& range, double scale) {
  auto value = scalar_number(context, node, key);
  if (!value) return value;
  const double scaled = *value * scale;
  if (!(scaled >= range.min && scaled <= range.max)) {
    return key_error(context, node, key,
                     "is " + bound(scaled, "") + ", outside " + bound(range.min, "") + " .. " +
                         bound(range.max, range.unit));
  }
  return scaled;
}

}  // namespace

core::Result<double> Fields::number(const std::string& key, const Range& range, double scale,
                                    std::optional<double> fallback) {
  const YAML::Node value = take(key);
  if (!value) {
    if (fallback) return *fallback;
    return error(key, "missing required field");
  }
  return in_range(*context_, value, path(key), range, scale);
}

core::Result<long> Fields::integer(const std::string& key, long min, long max, std::optional<long> fallback) {
  const YAML::Node node = take(key);
  if (!node) {
    if (fallback) return *fallback;
    return error(key, "missing required field");
  }
  auto value = scalar_number(*context_, node, path(key));
  if (!value) return std::unexpected(value.error());
  if (*value != std::floor(*value)) return error(key, "expected a whole number");
  if (*value < static_cast<double>(min) || *value > static_cast<double>(max)) {
    return error(key, "must be between " + std::to_string(min) + " and " + std::to_string(max));
  }
  return static_cast<long>(*value);
}

core::Result<std::vector<double>> Fields::numbers(const std::string& key, std::size_t count,
                                                  const Range& range, double scale) {
  const YAML::Node value = take(key);
  if (!value) return error(key, "missing required field");
  if (!value.IsSequence() || value.size() != count) {
    return error(key, "expected a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> result;
  for (std::size_t i = 0; i < count; ++i) {
    auto item = in_range(*context_, value[i], path(key), range, scale);
    if (!item) return std::unexpected(item.error());
    result.push_back(*item);
  }
  return result;
}

core::Result<Fields> Fields::map(const std::string& key) {
  const YAML::Node value = take(key);
  if (!value) return error(key, "missing required field");
  return Fields::of(*context_, value, path(key));
}

core::Result<void> Fields::finish() const {
  for (const auto& entry : map_) {
    const std::string key = entry.first.Scalar();
    if (!read_.contains(key)) return key_error(*context_, entry.first, path(key), "unknown key");
  }
  return {};
}

}  // namespace eugene::scenes
