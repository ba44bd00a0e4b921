#include "scenes/yaml_fields.h"

#include <charconv>
#include <cmath>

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
  return value.Scalar();
}

core::Result<double> Fields::number(const std::string& key, std::optional<double> fallback) {
  const YAML::Node value = take(key);
  if (!value) {
    if (fallback) return *fallback;
    return error(key, "missing required field");
  }
  return scalar_number(*context_, value, path(key));
}

core::Result<double> Fields::positive(const std::string& key, std::optional<double> fallback) {
  auto value = number(key, fallback);
  if (value && !(*value > 0.0)) return error(key, "must be positive");
  return value;
}

core::Result<long> Fields::integer(const std::string& key, long min, long max, std::optional<long> fallback) {
  auto value = number(key, fallback ? std::optional<double>(static_cast<double>(*fallback)) : std::nullopt);
  if (!value) return std::unexpected(value.error());
  if (*value != std::floor(*value)) return error(key, "expected a whole number");
  if (*value < static_cast<double>(min) || *value > static_cast<double>(max)) {
    return error(key, "must be between " + std::to_string(min) + " and " + std::to_string(max));
  }
  return static_cast<long>(*value);
}

core::Result<std::vector<double>> Fields::numbers(const std::string& key, std::size_t count) {
  const YAML::Node value = take(key);
  if (!value) return error(key, "missing required field");
  if (!value.IsSequence() || value.size() != count) {
    return error(key, "expected a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> result;
  for (std::size_t i = 0; i < count; ++i) {
    auto item = scalar_number(*context_, value[i], path(key));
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
