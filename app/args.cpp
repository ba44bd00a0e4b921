#include "app/args.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "core/files.h"

namespace eugene::app {

using core::ErrorCode;
using core::fail;

std::optional<std::string> Args::value(const std::string& name) const {
  const auto it = values.find(name);
  if (it == values.end()) return std::nullopt;
  return it->second;
}

core::Result<Args> parse_args(const std::vector<std::string>& argv,
                              const std::set<std::string>& value_options,
                              const std::set<std::string>& flag_options) {
  Args args;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& word = argv[i];
    if (word.size() < 2 || word[0] != '-') {
      args.positional.push_back(word);
      continue;
    }
    std::string name = word;
    std::optional<std::string> inline_value;
    if (const auto eq = word.find('='); eq != std::string::npos) {
      name = word.substr(0, eq);
      inline_value = word.substr(eq + 1);
    }
    if (value_options.contains(name)) {
      if (inline_value) {
        args.values[name] = *inline_value;
      } else if (i + 1 < argv.size()) {
        args.values[name] = argv[++i];
      } else {
        return fail(ErrorCode::kUsage, "option " + name + " needs a value");
      }
    } else if (flag_options.contains(name) && !inline_value) {
      args.flags.insert(name);
    } else {
      return fail(ErrorCode::kUsage, "unknown option " + word + " (see eugene --help)");
    }
  }
  return args;
}

namespace {

// The same file, through links of either kind, or the same path yet to be made.
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ec, ec_a, ec_b;
  if (std::filesystem::equivalent(a, b, ec) && !ec) return true;
  const auto normal_a = std::filesystem::weakly_canonical(a, ec_a);
  const auto normal_b = std::filesystem::weakly_canonical(b, ec_b);
  return !ec_a && !ec_b && normal_a == normal_b;
}

}  // namespace

core::Result<void> check_output_files(const std::vector<std::string>& outputs,
                                      const std::vector<std::filesystem::path>& inputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    if (auto usable = core::check_output_file(outputs[i]); !usable) return usable;
    for (const std::filesystem::path& input : inputs) {
      if (same_file(outputs[i], input))
        return fail(ErrorCode::kUsage, "is also an input: writing it would destroy it", outputs[i]);
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (same_file(outputs[i], outputs[j]))
        return fail(ErrorCode::kUsage, "is named for two outputs", outputs[i]);
    }
  }
  return {};
}

core::Result<double> parse_number(const std::string& option, const std::string& text) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
    return fail(ErrorCode::kUsage, "option " + option + " needs a number, got '" + text + "'");
  }
  return value;
}

std::vector<std::filesystem::path> search_path_option(const Args& args) {
  std::vector<std::filesystem::path> folders;
  if (auto dirs = args.value("--search-path")) {
    std::stringstream in(*dirs);
    for (std::string dir; std::getline(in, dir, ':');)
      if (!dir.empty()) folders.emplace_back(dir);
  }
  return folders;
}

}  // namespace eugene::app
