#pragma once
// Runs the built `eugene` binary as a user runs it: its exit status, stdout
// and stderr, for the command-line tests.

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/support/test_paths.h"

namespace eugene::testing {

struct Outcome {
  int status = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::string quoted(const std::filesystem::path& path) { return "'" + path.string() + "'"; }

// `eugene ARGS`, with its output captured under a temporary folder `name`;
// `environment` ("NAME=VALUE ") is set for the command only.
inline Outcome eugene(const std::string& args, const std::string& name, const std::string& environment = {}) {
  const std::filesystem::path dir = temp_dir("cli_" + name);
  const std::filesystem::path out = dir / "stdout", err = dir / "stderr";
  const std::string command = environment + (binary_dir() / "eugene").string() + " " + args + " >" +
                              out.string() + " 2>" + err.string();
  const int raw = std::system(command.c_str());
  Outcome run;
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  run.out = slurp(out);
  run.err = slurp(err);
  return run;
}

}  // namespace eugene::testing
