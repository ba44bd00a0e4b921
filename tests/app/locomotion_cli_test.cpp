// `eugene locomotion` run as a user runs it: the project's own library
// following a path specification, and the bad inputs it must refuse.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "locomotion/path_spec.h"
#include "mocap/bvh.h"
#include "tests/support/run_eugene.h"
#include "tests/support/test_paths.h"

namespace eugene {
namespace {

namespace fs = std::filesystem;

using testing::eugene;
using testing::Outcome;
using testing::quoted;

std::string library() { return quoted(testing::source_dir() / "assets" / "motion"); }

fs::path write_spec(const fs::path& dir, const std::string& text) {
  const fs::path spec = dir / "walk.path";
  std::ofstream(spec) << text;
  return spec;
}

TEST(LocomotionCli, FollowsAPathSpecAndWritesTheClipAndItsFigures) {
  const fs::path dir = testing::temp_dir("locomotion_cli_ok");
  const std::string text = "speed 1.0\nfrom_rest\nto_rest\nstraight 2\narc 2 90\nstraight 1\n";
  const fs::path spec = write_spec(dir, text);
  const fs::path clip = dir / "walk.bvh", report = dir / "walk.json";
  const Outcome run = eugene("locomotion --library " + library() + " --path " + quoted(spec) +
                                 " --fps 30 -o " + quoted(clip) + " --report " + quoted(report) + " --quiet",
                             "ok");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(run.out.empty());

  auto trajectory = locomotion::parse_path_spec(text, spec.string(), 30.0);
  ASSERT_TRUE(trajectory) << trajectory.error().what();
  auto bvh = mocap::read_bvh(clip);
  ASSERT_TRUE(bvh) << bvh.error().what();
  EXPECT_EQ(bvh->clip.frame_count(), trajectory->frame_count());
  EXPECT_DOUBLE_EQ(bvh->clip.fps, 30.0);

  const auto figures = nlohmann::json::parse(testing::slurp(report));
  EXPECT_EQ(figures["frames"], trajectory->frame_count());
  EXPECT_LE(figures["foot_skate_design_contacts_mm_per_frame"]["mean"].get<double>(), 1.0);
  EXPECT_LE(figures["foot_skate_design_contacts_mm_per_frame"]["max"].get<double>(), 5.0);
  EXPECT_LE(figures["path_error_cm"]["rms"].get<double>(), 2.0);
  EXPECT_GE(figures["play_rate"]["min"].get<double>(), 0.75 - 1e-9);
  // The walking figures, the output against the library's own cycles.
  const auto& walking = figures["walking"];
  EXPECT_GT(walking["frames"].get<int>(), 0);
  EXPECT_GE(walking["stance_knee_flexion_min_deg"]["output"].get<double>(), 0.0);
  EXPECT_LE(walking["stance_knee_flexion_min_deg"]["output"].get<double>(),
            walking["stance_knee_flexion_min_deg"]["source"].get<double>() + 22.0);
  EXPECT_NEAR(walking["pelvis_height_median_m"]["output"].get<double>(),
              walking["pelvis_height_median_m"]["source"].get<double>(), 0.026);
  EXPECT_GT(figures["floor_slide"]["runs"].get<int>(), 0);
  EXPECT_GT(figures["rest_poses"]["frames"].get<int>(), 0);
  // The project's walk swings its arms clear of its body.
  EXPECT_EQ(figures["self_penetration"]["frames_over_5mm"].get<int>(), 0);
  EXPECT_TRUE(figures["warnings"].empty());
}

TEST(LocomotionCli, WarnsOnStderrAndInTheReportWhenTheLibraryDoesNotCoverThePath) {
  const fs::path dir = testing::temp_dir("locomotion_cli_uncovered");
  // The project's library walks 0.6..1.5 m/s.
  const fs::path spec = write_spec(dir, "speed 2.2\nstraight 12\n");
  const fs::path clip = dir / "walk.bvh", report = dir / "walk.json";
  const Outcome run = eugene("locomotion --library " + library() + " --path " + quoted(spec) + " -o " +
                                 quoted(clip) + " --report " + quoted(report) + " --quiet",
                             "uncovered");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("eugene locomotion: warning: "), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("v 2.20..2.20 m/s"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("the library covers v "), std::string::npos) << run.err;
  const auto figures = nlohmann::json::parse(testing::slurp(report));
  ASSERT_EQ(figures["warnings"].size(), 1u);
  EXPECT_EQ(run.err, "eugene locomotion: warning: " + figures["warnings"][0].get<std::string>() + "\n");
  EXPECT_GT(figures["uncovered_hull_frames"].get<int>(), 0.9 * figures["frames"].get<int>());
}

TEST(LocomotionCli, ABadPathSpecNamesItsLineAndLeavesNoOutput) {
  const fs::path dir = testing::temp_dir("locomotion_cli_bad");
  const fs::path spec = write_spec(dir, "speed 1.0\nzigzag 3\n");
  const fs::path clip = dir / "walk.bvh";
  const Outcome run =
      eugene("locomotion --library " + library() + " --path " + quoted(spec) + " -o " + quoted(clip), "bad");
  EXPECT_EQ(run.status, 65);
  EXPECT_TRUE(run.err.starts_with(spec.string() + ":2:")) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_FALSE(fs::exists(clip));
}

TEST(LocomotionCli, UsageErrorsAre64AndAMissingLibraryIs66) {
  const fs::path dir = testing::temp_dir("locomotion_cli_usage");
  const fs::path spec = write_spec(dir, "speed 1.0\nstraight 2\n");
  const std::string path = " --path " + quoted(spec);
  EXPECT_EQ(eugene("locomotion --library " + library() + path, "no_output").status, 64);
  const Outcome glb =
      eugene("locomotion --library " + library() + path + " -o " + quoted(dir / "walk.glb"), "glb");
  EXPECT_EQ(glb.status, 64);
  EXPECT_NE(glb.err.find("BVH"), std::string::npos) << glb.err;
  EXPECT_FALSE(fs::exists(dir / "walk.glb"));
  EXPECT_EQ(eugene("locomotion --library " + library() + path + " --fps x -o " + quoted(dir / "w.bvh"), "fps")
                .status,
            64);
  EXPECT_EQ(eugene("locomotion --library /nonexistent/eugene/motion" + path + " -o " + quoted(dir / "w.bvh"),
                   "missing")
                .status,
            66);
}

}  // namespace
}  // namespace eugene
