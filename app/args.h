#pragma once
// A small command-line reader: positional words and --options, with the
// usage errors (exit 64) every subcommand reports the same way.

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"

namespace eugene::app {

struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;  // --key VALUE or --key=VALUE
  std::set<std::string> flags;                // --flag

  bool flag(const std::string& name) const { return flags.contains(name); }
  std::optional<std::string> value(const std::string& name) const;
};

// Splits argv (after the subcommand words). `value_options` take a value;
// `flag_options` do not; anything else starting with '-' is a usage error.
core::Result<Args> parse_args(const std::vector<std::string>& argv,
                              const std::set<std::string>& value_options,
                              const std::set<std::string>& flag_options);

core::Result<double> parse_number(const std::string& option, const std::string& text);

}  // namespace eugene::app
