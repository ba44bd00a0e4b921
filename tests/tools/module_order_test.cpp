// The modules are used one way only (docs/architecture.md): a file includes
// headers of its own module or of modules below it, never above.

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/test_paths.h"

namespace eugene {
namespace {

namespace fs = std::filesystem;

TEST(ModuleOrder, NoIncludeRunsBackUp) {
  const std::string order[] = {"core",     "mocap",     "kinematics", "locomotion", "scenes", "planning",
                               "pipeline", "exporters", "render",     "jobs",       "app"};
  std::map<std::string, int> rank;
  for (int i = 0; i < static_cast<int>(std::size(order)); ++i) rank[order[i]] = i;
  const std::regex include(R"re(^#include "(\w+)/)re");
  int files = 0;
  for (const auto& [module, level] : rank) {
    const fs::path dir = testing::source_dir() / module;
    if (!fs::is_directory(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string extension = entry.path().extension().string();
      if (extension != ".h" && extension != ".cpp") continue;
      ++files;
      std::ifstream in(entry.path());
      for (std::string line; std::getline(in, line);) {
        std::smatch match;
        if (!std::regex_search(line, match, include)) continue;
        const auto used = rank.find(match[1].str());
        if (used == rank.end()) continue;
        EXPECT_LE(used->second, level) << module << "/" << entry.path().filename().string() << ": " << line;
      }
    }
  }
  EXPECT_GT(files, 100);
}

}  // namespace
}  // namespace eugene
