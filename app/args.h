#pragma once
// A small command-line reader: positional words and --options, with the
// usage errors (exit 64) every subcommand reports the same way.

#include <filesystem>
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

// Before any work: every output file may be written (core::check_output_file),
// none is one of the `inputs` (nor, when it does not exist yet, names the same
// path) and no two outputs are the same file. kUsage or kCannotWrite.
core::Result<void> check_output_files(const std::vector<std::string>& outputs,
                                      const std::vector<std::filesystem::path>& inputs);

// The folders of --search-path DIRS, separated by ':' (none when absent).
std::vector<std::filesystem::path> search_path_option(const Args& args);

core::Result<double> parse_number(const std::string& option, const std::string& text);

}  // namespace eugene::app
