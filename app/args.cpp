#include "app/args.h"

#include <charconv>
#include <cmath>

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

core::Result<double> parse_number(const std::string& option, const std::string& text) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
    return fail(ErrorCode::kUsage, "option " + option + " needs a number, got '" + text + "'");
  }
  return value;
}

}  // namespace eugene::app
