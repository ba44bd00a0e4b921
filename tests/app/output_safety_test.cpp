// What a careless -o or --roadmap names is never destroyed: every command
// refuses, before any work, an output that would replace a folder, a device,
// a link, one of its inputs, a folder of someone else's files or a file that
// is not a roadmap, and leaves it exactly as it was.

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/run_eugene.h"
#include "tests/support/test_paths.h"

namespace eugene {
namespace {

namespace fs = std::filesystem;

using testing::eugene;
using testing::quoted;
using testing::slurp;

void expect_refused_at_once(const testing::Outcome& run, int status, const std::string& message) {
  EXPECT_EQ(run.status, status) << run.err;
  EXPECT_NE(run.err.find(message), std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;  // no progress: no work done
}

TEST(OutputSafety, AnimateNeverReplacesAFileTheInputSceneOrSomeoneElsesFolder) {
  const fs::path dir = testing::temp_dir("safety_animate");
  std::ofstream(dir / "precious") << "precious\n";
  fs::copy_file(testing::source_dir() / "assets" / "scenes" / "mariachi.yaml", dir / "scene.yaml");
  const std::string scene_text = slurp(dir / "scene.yaml");
  fs::create_directory(dir / "theirs");
  std::ofstream(dir / "theirs" / "notes.txt") << "notes\n";

  expect_refused_at_once(eugene("animate mariachi -o " + quoted(dir / "precious"), "safety_file"), 73,
                         "precious: is not a folder");
  EXPECT_EQ(slurp(dir / "precious"), "precious\n");
  expect_refused_at_once(
      eugene("animate " + quoted(dir / "scene.yaml") + " -o " + quoted(dir / "scene.yaml"), "safety_scene"),
      73, "scene.yaml: is not a folder");
  EXPECT_EQ(slurp(dir / "scene.yaml"), scene_text);
  expect_refused_at_once(eugene("animate mariachi -o " + quoted(dir / "theirs"), "safety_theirs"), 73,
                         "theirs: is not an Eugene output folder ('notes.txt')");
  EXPECT_EQ(slurp(dir / "theirs" / "notes.txt"), "notes\n");
  expect_refused_at_once(eugene("animate mariachi -o ''", "safety_empty"), 64, "output folder name is empty");
  // A scene inside the folder the run replaces would go with it.
  fs::create_directory(dir / "ours");
  std::ofstream(dir / "ours" / ".eugene-output") << "eugene output folder\nscene.yaml\n";
  fs::copy_file(dir / "scene.yaml", dir / "ours" / "scene.yaml");
  const auto inside = eugene("animate " + quoted(dir / "ours" / "scene.yaml") + " -o " + quoted(dir / "ours"),
                             "safety_inside");
  EXPECT_EQ(inside.status, 64) << inside.err;
  EXPECT_NE(inside.err.find("is inside the output folder"), std::string::npos) << inside.err;
  EXPECT_EQ(slurp(dir / "ours" / "scene.yaml"), scene_text);
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string().find("eugene-partial"), std::string::npos) << entry.path();
}

TEST(OutputSafety, AnimateWritesThroughATrailingSlashAndReplacesItsOwnOutput) {
  const fs::path dir = testing::temp_dir("safety_slash") / "out";
  const auto first =
      eugene("animate mariachi -o " + quoted(fs::path(dir.string() + "/")) + " --quiet", "safety_slash");
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_TRUE(fs::is_regular_file(dir / "scene.glb"));
  EXPECT_NE(slurp(dir / ".eugene-output").find("\nreport.json\n"), std::string::npos);
  const auto again = eugene("animate mariachi -o " + quoted(dir) + " --quiet", "safety_again");
  ASSERT_EQ(again.status, 0) << again.err;
  // A file the user put in it makes it theirs.
  std::ofstream(dir / "mine.txt") << "mine\n";
  expect_refused_at_once(eugene("animate mariachi -o " + quoted(dir), "safety_mine"), 73,
                         "holds files no run of Eugene's wrote ('mine.txt')");
  EXPECT_EQ(slurp(dir / "mine.txt"), "mine\n");
}

TEST(OutputSafety, RoadmapNeverOverwritesWhatIsNotARoadmap) {
  const fs::path dir = testing::temp_dir("safety_roadmap");
  fs::copy_file(testing::source_dir() / "assets" / "scenes" / "mariachi.yaml", dir / "scene.yaml");
  const std::string scene_text = slurp(dir / "scene.yaml");
  fs::create_directory(dir / "folder");
  const std::string plan = " -o " + quoted(dir / "plan.json") + " --quiet";
  expect_refused_at_once(eugene("plan mariachi --roadmap " + quoted(dir / "scene.yaml") + plan, "rm_yaml"),
                         73, "scene.yaml: is not a roadmap file of Eugene's");
  EXPECT_EQ(slurp(dir / "scene.yaml"), scene_text);
  expect_refused_at_once(eugene("plan mariachi --roadmap /dev/null" + plan, "rm_null"), 73,
                         "/dev/null: is not a regular file");
  EXPECT_EQ(fs::symlink_status("/dev/null").type(), fs::file_type::character);
  expect_refused_at_once(eugene("plan mariachi --roadmap " + quoted(dir / "folder") + plan, "rm_folder"), 73,
                         "folder: is a folder");
  expect_refused_at_once(
      eugene("animate mariachi --roadmap " + quoted(dir / "scene.yaml") + " -o " + quoted(dir / "out"),
             "rm_a"),
      73, "scene.yaml: is not a roadmap file of Eugene's");
  EXPECT_EQ(slurp(dir / "scene.yaml"), scene_text);
  EXPECT_FALSE(fs::exists(dir / "plan.json"));
  EXPECT_FALSE(fs::exists(dir / "out"));
  // An empty file (mktemp's) becomes a roadmap; a roadmap is rewritten.
  std::ofstream(dir / "empty.roadmap").flush();
  ASSERT_EQ(eugene("plan mariachi --roadmap " + quoted(dir / "empty.roadmap") + plan, "rm_empty").status, 0);
  EXPECT_EQ(slurp(dir / "empty.roadmap").substr(0, 7), "EUGRMAP");
  ASSERT_EQ(eugene("plan mariachi --roadmap " + quoted(dir / "empty.roadmap") + plan, "rm_again").status, 0);
  // A roadmap kept inside the output folder would be deleted by the next run.
  const auto inside =
      eugene("animate mariachi --roadmap " + quoted(dir / "out" / "r.roadmap") + " -o " + quoted(dir / "out"),
             "rm_in");
  EXPECT_EQ(inside.status, 64) << inside.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(OutputSafety, FileOutputsRefuseDevicesLinksAndTheirOwnInputs) {
  const fs::path dir = testing::temp_dir("safety_files");
  fs::copy_file(testing::source_dir() / "assets" / "scenes" / "mariachi.yaml", dir / "scene.yaml");
  const std::string scene_text = slurp(dir / "scene.yaml");
  std::ofstream(dir / "target") << "target\n";
  fs::create_symlink(dir / "target", dir / "link");
  const fs::path motion = testing::source_dir() / "assets" / "motion";
  const fs::path clip = motion / "walk_v060_straight.bvh";
  const std::string clip_text = slurp(clip);

  expect_refused_at_once(
      eugene("plan " + quoted(dir / "scene.yaml") + " -o " + quoted(dir / "scene.yaml"), "p1"), 64,
      "scene.yaml: is also an input");
  expect_refused_at_once(eugene("plan mariachi -o " + quoted(dir / "link"), "p2"), 73,
                         "link: is a symbolic link");
  expect_refused_at_once(eugene("plan mariachi -o /dev/null", "p3"), 73, "/dev/null: is not a regular file");
  expect_refused_at_once(
      eugene("plan mariachi -o " + quoted(dir / "x.json") + " --png " + quoted(dir / "x.json"), "p4"), 64,
      "x.json: is named for two outputs");
  expect_refused_at_once(eugene("mocap inspect " + quoted(motion) + " -o /dev/null", "i1"), 73,
                         "/dev/null: is not a regular file");
  expect_refused_at_once(eugene("mocap inspect " + quoted(clip) + " -o " + quoted(clip), "i2"), 64,
                         "is also an input");
  expect_refused_at_once(eugene("mocap space " + quoted(motion) + " --png " + quoted(dir / "link"), "s1"), 73,
                         "link: is a symbolic link");
  expect_refused_at_once(
      eugene("locomotion --library " + quoted(motion) + " --path " +
                 quoted(testing::source_dir() / "assets" / "paths" / "straight_v080.path") + " -o " +
                 quoted(clip),
             "l1"),
      64, "is inside the motion library");
#ifdef EUGENE_WITH_RENDERER
  const fs::path png = testing::source_dir() / "tests" / "golden" / "walk_frame_0000.png";
  expect_refused_at_once(
      eugene("compare " + quoted(png) + " " + quoted(png) + " --diff " + quoted(dir / "link"), "c1"), 73,
      "link: is a symbolic link");
  expect_refused_at_once(eugene("render mariachi --frames 0 --size 64x48 -o " + quoted(dir / "target"), "r1"),
                         73, "-o needs a folder");
#endif
  EXPECT_EQ(slurp(dir / "scene.yaml"), scene_text);
  EXPECT_EQ(slurp(dir / "target"), "target\n");
  EXPECT_TRUE(fs::is_symlink(dir / "link"));
  EXPECT_EQ(slurp(clip), clip_text);
  EXPECT_EQ(fs::symlink_status("/dev/null").type(), fs::file_type::character);
}

// Runs killed at any moment (kill -9) leave staging or replaced folders
// beside DIR; the next run cleans them up, and DIR is never lost.
TEST(OutputSafety, KilledRunsLeaveNothingTheNextRunDoesNotCleanUp) {
  const fs::path parent = testing::temp_dir("safety_killed");
  const fs::path dir = parent / "out";
  ASSERT_EQ(eugene("animate mariachi -o " + quoted(dir) + " --quiet", "killed_first").status, 0);
  const std::string binary = (testing::binary_dir() / "eugene").string();
  for (const char* delay : {"0.05", "0.2", "0.4", "0.6", "0.8", "1.0"}) {
    const std::string command = "'" + binary + "' animate mariachi --quiet -o " + quoted(dir) +
                                " >/dev/null 2>&1 & pid=$!; sleep " + delay + "; kill -9 $pid; wait $pid";
    std::system(command.c_str());
    // Whenever it died, an earlier complete output is still there or comes back.
  }
  ASSERT_EQ(eugene("animate mariachi -o " + quoted(dir) + " --quiet", "killed_last").status, 0);
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(parent)) left.push_back(entry.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"out"});
  EXPECT_TRUE(fs::is_regular_file(dir / "scene.glb"));
}

}  // namespace
}  // namespace eugene
