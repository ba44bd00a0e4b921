// `eugene mocap inspect` run as a user runs it: the built binary, its exit
// status, its stdout and stderr.

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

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
using testing::slurp;

fs::path bandai(const std::string& stem) {
  return testing::shared_dir() / "mocap" / "bandai-namco-2" / ("dataset-2_" + stem + ".bvh");
}

std::size_t count_lines(const std::string& text) {
  std::size_t lines = 0;
  for (char c : text) lines += c == '\n';
  return lines;
}

TEST(MocapInspect, JsonOfARealFileHasItsCycles) {
  EUGENE_REQUIRE_SHARED();
  const Outcome run = eugene("mocap inspect --json " + quoted(bandai("walk_active_001")), "json");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(run.err.empty()) << run.err;
  const auto doc = nlohmann::json::parse(run.out);
  ASSERT_EQ(doc.at("clips").size(), 1u);
  const auto& clip = doc["clips"][0];
  EXPECT_EQ(clip.at("joints"), 22);
  EXPECT_EQ(clip.at("frames"), 207);
  EXPECT_DOUBLE_EQ(clip.at("fps").get<double>(), 30.0);
  EXPECT_EQ(clip.at("conversion").at("up_axis"), "Y");
  EXPECT_EQ(clip.at("roles").at("pelvis"), "Hips");
  ASSERT_GE(clip.at("cycles").size(), 4u);
  int steady = 0;
  for (const auto& cycle : clip["cycles"]) {
    if (!cycle.at("steady").get<bool>()) continue;
    ++steady;
    EXPECT_NEAR(cycle.at("v").get<double>(), 1.45, 0.15);  // the clip's ~1.45 m/s pace
    EXPECT_LT(cycle.at("end_frame").get<int>(), 207);
  }
  EXPECT_EQ(clip.at("steady_cycles"), steady);
}

TEST(MocapInspect, TextIsAlignedAndOutputIsDeterministic) {
  EUGENE_REQUIRE_SHARED();
  const std::string args = "mocap inspect " + quoted(bandai("walk-turn-left_active_001"));
  const Outcome first = eugene(args, "text1"), second = eugene(args, "text2");
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_EQ(first.out, second.out);
  EXPECT_NE(first.out.find("22 joints"), std::string::npos) << first.out;
  EXPECT_NE(first.out.find("omega [rad/s]"), std::string::npos) << first.out;
  // Table rows start with the cycle number right-aligned in the same column.
  std::istringstream lines(first.out);
  int rows = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.size() > 7 && line.starts_with("      ") && std::isdigit(static_cast<unsigned char>(line[6])))
      ++rows;
  }
  EXPECT_GE(rows, 3);
}

TEST(MocapInspect, OutputFileIsWrittenWhole) {
  EUGENE_REQUIRE_SHARED();
  const fs::path out = testing::temp_dir("mocap_inspect_o") / "report.json";
  const Outcome run =
      eugene("mocap inspect --json -o " + quoted(out) + " " + quoted(bandai("walk_elderly_001")), "o");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(run.out.empty());
  const auto doc = nlohmann::json::parse(slurp(out));
  EXPECT_GE(doc.at("clips").at(0).at("steady_cycles").get<int>(), 8);
}

TEST(MocapInspect, BadSingleFileExitsWithItsCodeAndOneLine) {
  const fs::path dir = testing::temp_dir("mocap_inspect_bad_in");
  const fs::path bad = dir / "broken.bvh";
  std::ofstream(bad) << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n";
  const Outcome run = eugene("mocap inspect " + quoted(bad), "bad");
  EXPECT_EQ(run.status, 65);
  EXPECT_TRUE(run.out.empty());
  EXPECT_EQ(count_lines(run.err), 1u) << run.err;
  EXPECT_TRUE(run.err.starts_with(bad.string() + ":")) << run.err;
}

TEST(MocapInspect, MissingFileIs66AndUsageErrorsAre64) {
  EXPECT_EQ(eugene("mocap inspect /nonexistent/eugene/clip.bvh", "missing").status, 66);
  EXPECT_EQ(eugene("mocap inspect", "noargs").status, 64);
  EXPECT_EQ(eugene("mocap inspect x.bvh --up W", "badup").status, 64);
  EXPECT_EQ(eugene("mocap inspect x.bvh --unit -1", "badunit").status, 64);
}

TEST(MocapInspect, FolderRunContinuesPastABadFileAndExits1) {
  EUGENE_REQUIRE_SHARED();
  const fs::path dir = testing::temp_dir("mocap_inspect_dir_in");
  fs::copy_file(bandai("walk_exhausted_001"), dir / "b_good.bvh");
  std::ofstream(dir / "a_bad.bvh") << "not a bvh file\n";
  std::ofstream(dir / "notes.txt") << "ignored\n";
  const Outcome run = eugene("mocap inspect --json " + quoted(dir), "dir");
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(count_lines(run.err), 1u) << run.err;
  EXPECT_NE(run.err.find("a_bad.bvh"), std::string::npos) << run.err;
  const auto doc = nlohmann::json::parse(run.out);
  ASSERT_EQ(doc.at("clips").size(), 1u);
  EXPECT_NE(doc["clips"][0].at("file").get<std::string>().find("b_good.bvh"), std::string::npos);
  ASSERT_EQ(doc.at("errors").size(), 1u);
  EXPECT_GE(doc["clips"][0].at("cycles").size(), 5u);
}

// A valid BVH of something that is not a whole person (here a hip and one
// leg) is reported — skeleton, units, the roles there are — with the reason
// there is no gait analysis, exit 0: only commands that need the roles refuse.
TEST(MocapInspect, ASkeletonThatIsNotAPersonIsReportedNotRefused) {
  const fs::path file = testing::test_data("bvh/good/legs_only.bvh");
  const Outcome text = eugene("mocap inspect " + quoted(file), "legs_text");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("skeleton   3 joints, root Hips"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("roles      pelvis=Hips"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("gait       gait analysis needs the roles neck, head,"), std::string::npos)
      << text.out;
  const Outcome json = eugene("mocap inspect --json " + quoted(file), "legs_json");
  ASSERT_EQ(json.status, 0) << json.err;
  const auto clip = nlohmann::json::parse(json.out)["clips"][0];
  EXPECT_EQ(clip["joints"], 3);
  EXPECT_EQ(clip["roles"]["pelvis"], "Hips");
  EXPECT_EQ(clip["cycles"].size(), 0u);
  EXPECT_NE(clip["gait_analysis"].get<std::string>().find("needs the roles"), std::string::npos);
  // A library made of it cannot animate anyone: that command refuses.
  const fs::path library = testing::temp_dir("legs_library");
  fs::copy_file(file, library / "legs_only.bvh");
  const Outcome space = eugene("mocap space " + quoted(library), "legs_space");
  EXPECT_EQ(space.status, 65) << space.err;
}

}  // namespace
}  // namespace eugene
