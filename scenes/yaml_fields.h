#pragma once
// Typed, checked reading of a YAML map for the scene loader: every error is
// "file:line: key: reason" with the dotted key path, and keys nobody read are
// reported as unknown. yaml-cpp types stay behind this header's users' .cpp.

#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/geometry.h"

namespace eugene::scenes {

// The values a number may take, in SI units after the file's scale: every
// number of the schema has one, so nothing absurd (1e300 m, 1e-300 fps)
// reaches the stages. Messages give the bounds with `unit`.
struct Range {
  double min = 0.0, max = 0.0;  // inclusive
  const char* unit = "";        // " m", " deg", ... as printed after a bound
};

struct YamlContext {
  std::string file;  // as named in messages
};

int line_of(const YAML::Node& node);  // 1-based

std::unexpected<core::Error> key_error(const YamlContext& context, const YAML::Node& node,
                                       const std::string& key, const std::string& reason);

class Fields {
 public:
  // `node` must be a map; `path` is its dotted key path ("actors[0]").
  static core::Result<Fields> of(const YamlContext& context, const YAML::Node& node, std::string path);

  bool has(const std::string& key) const;
  YAML::Node node(const std::string& key) const;  // null Node when absent
  std::string path(const std::string& key) const;
  int line() const { return line_of(map_); }

  // Valid UTF-8 without control characters (names end up in JSON and node names).
  core::Result<std::string> text(const std::string& key, std::optional<std::string> fallback = std::nullopt);
  // The file's number times `scale` (e.g. metres per file unit), within
  // `range`; `fallback` (already SI, not checked) makes the key optional.
  core::Result<double> number(const std::string& key, const Range& range, double scale = 1.0,
                              std::optional<double> fallback = std::nullopt);
  core::Result<long> integer(const std::string& key, long min, long max,
                             std::optional<long> fallback = std::nullopt);
  // `count` numbers, each as number() would read it.
  core::Result<std::vector<double>> numbers(const std::string& key, std::size_t count, const Range& range,
                                            double scale = 1.0);
  // A sub-map, marked as read.
  core::Result<Fields> map(const std::string& key);
  // Marks a key as read without reading it (the caller handles the node).
  YAML::Node take(const std::string& key);

  // kBadInput for the first key (in file order) that no reader asked for.
  core::Result<void> finish() const;

  const YamlContext& context() const { return *context_; }
  std::unexpected<core::Error> error(const std::string& key, const std::string& reason) const;

 private:
  Fields(const YamlContext& context, YAML::Node map, std::string path);
  YAML::Node lookup(const std::string& key) const;

  const YamlContext* context_;
  YAML::Node map_;
  std::string path_;
  std::set<std::string> read_;
};

core::Result<double> scalar_number(const YamlContext& context, const YAML::Node& node,
                                   const std::string& key);

// Why `text` is unusable as a name or path (invalid UTF-8, a control
// character such as NUL), or empty when it is fine.
std::string text_problem(const std::string& text);

}  // namespace eugene::scenes
