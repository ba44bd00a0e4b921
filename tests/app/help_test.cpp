// Every command answers --help and -h with its own usage on stdout, exit 0;
// `eugene --help` lists them all; a group word alone lists its commands.

#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/run_eugene.h"

namespace eugene {
namespace {

using testing::eugene;

TEST(Help, EveryCommandPrintsItsOwnUsage) {
  const std::vector<std::pair<const char*, const char*>> commands = {
      {"animate", "  animate [SCENE] -o DIR"},      {"plan", "  plan SCENE"},
#ifdef EUGENE_WITH_RENDERER
      {"render", "  render INPUT --frames"},        {"compare", "  compare A.png B.png"},
#endif
      {"locomotion", "  locomotion --library DIR"}, {"mocap inspect", "  mocap inspect FILE|DIR"},
      {"mocap space", "  mocap space DIR"}};
  for (const auto& [command, synopsis] : commands) {
    for (const char* flag : {"--help", "-h"}) {
      const auto run = eugene(std::string(command) + " " + flag, "help");
      EXPECT_EQ(run.status, 0) << command << " " << flag << ": " << run.err;
      EXPECT_EQ(run.out.rfind(synopsis, 0), 0u) << command << ": " << run.out;
      EXPECT_EQ(run.err, "") << command;
    }
    // Whatever else is on the line: help wins and does nothing else.
    const auto mixed = eugene(std::string(command) + " -o /nonexistent/x --help", "help_mixed");
    EXPECT_EQ(mixed.status, 0) << command;
  }
}

TEST(Help, TheGroupAndTheWholeList) {
  const auto group = eugene("mocap --help", "help_mocap");
  EXPECT_EQ(group.status, 0);
  EXPECT_NE(group.out.find("  mocap inspect"), std::string::npos);
  EXPECT_NE(group.out.find("  mocap space"), std::string::npos);
  EXPECT_EQ(group.out.find("  animate"), std::string::npos);
  const auto bare = eugene("mocap", "help_bare");
  EXPECT_EQ(bare.status, 64);
  EXPECT_NE(bare.err.find("  mocap inspect"), std::string::npos);
  const auto all = eugene("--help", "help_all");
  EXPECT_EQ(all.status, 0);
  for (const char* synopsis :
       {"  animate", "  plan", "  locomotion", "  mocap inspect", "  mocap space", "Exit status: 0 ok"})
    EXPECT_NE(all.out.find(synopsis), std::string::npos) << synopsis;
}

}  // namespace
}  // namespace eugene
