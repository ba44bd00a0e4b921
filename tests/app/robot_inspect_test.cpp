// `eugene robot inspect` run as a user runs it: what it prints of a URDF, and
// every file of the bad-URDF corpus refused as one line "file:line: reason"
// with exit 65 and no output file.

#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/run_eugene.h"
#include "tests/support/test_paths.h"

namespace eugene {
namespace {

namespace fs = std::filesystem;
using testing::eugene;
using testing::Outcome;
using testing::quoted;

TEST(RobotInspect, JsonListsTheDegreesOfFreedomAndTheirLimits) {
  const fs::path out = testing::temp_dir("robot_inspect_json") / "arm.json";
  const Outcome run = eugene(
      "robot inspect --json " + quoted(testing::test_data("urdf/two_link_arm.urdf")) + " -o " + quoted(out),
      "robot_json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto report = nlohmann::json::parse(testing::slurp(out));
  EXPECT_EQ(report["name"], "two_link_arm");
  EXPECT_EQ(report["dof"], 3);
  ASSERT_EQ(report["dofs"].size(), 3u);
  EXPECT_EQ(report["dofs"][0]["name"], "shoulder");
  EXPECT_DOUBLE_EQ(report["dofs"][0]["upper"].get<double>(), 3.0);
  EXPECT_TRUE(report["dofs"][1]["upper"].is_null());  // continuous: unbounded
  EXPECT_EQ(report["mimic_joints"][0]["follows"], "slide");
  EXPECT_DOUBLE_EQ(report["mass_kg"].get<double>(), 4.0);
}

TEST(RobotInspect, EveryBadUrdfIsOneLineWithItsLineNumberAndNoOutput) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(testing::test_data("urdf/bad"))) {
    if (entry.path().extension() != ".urdf") continue;
    ++files;
    const fs::path out = testing::temp_dir("robot_inspect_bad") / "report.txt";
    const Outcome run = eugene("robot inspect " + quoted(entry.path()) + " -o " + quoted(out), "robot_bad");
    EXPECT_EQ(run.status, 65) << entry.path();
    EXPECT_TRUE(run.err.starts_with(entry.path().string() + ":")) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    // "file:N: reason": a line number follows the file name.
    const std::string after = run.err.substr(entry.path().string().size() + 1);
    EXPECT_TRUE(!after.empty() && std::isdigit(static_cast<unsigned char>(after[0]))) << run.err;
    EXPECT_FALSE(fs::exists(out)) << entry.path();
  }
  EXPECT_GE(files, 15);
}

// A URDF named without a folder finds its relative meshes beside it.
TEST(RobotInspect, ABareFileNameFindsItsMeshes) {
  const Outcome run = eugene("robot inspect two_link_arm.urdf", "robot_bare",
                             "cd " + quoted(testing::test_data("urdf")) + " && ");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("1 meshes"), std::string::npos) << run.out;
}

TEST(RobotInspect, AbsentFileIs66) {
  const Outcome run =
      eugene("robot inspect " + quoted(testing::test_data("urdf/absent.urdf")), "robot_absent");
  EXPECT_EQ(run.status, 66);
  EXPECT_NE(run.err.find("absent.urdf"), std::string::npos);
}

}  // namespace
}  // namespace eugene
