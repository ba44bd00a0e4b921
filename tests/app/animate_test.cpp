// `eugene animate` and `eugene plan` run as a user runs them: the built
// binary, its exit status, its outputs.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "mocap/bvh.h"
#include "mocap/roles.h"
#include "tests/planning/planning_scene_yaml.h"
#include "tests/support/gltf_json.h"
#include "tests/support/run_eugene.h"
#include "tests/support/test_paths.h"

namespace eugene {
namespace {

namespace fs = std::filesystem;

using testing::eugene;
using testing::quoted;
using testing::slurp;

// A scene file in a temporary folder whose `motion` folder is the project's library.
fs::path write_scene(const std::string& yaml, const std::string& name) {
  const fs::path dir = testing::temp_dir("animate_scene_" + name);
  fs::create_directory_symlink(testing::source_dir() / "assets" / "motion", dir / "motion");
  const fs::path file = dir / "scene.yaml";
  std::ofstream(file) << yaml;
  return file;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(Animate, MariachiWritesEveryOutputAndTheGlbPassesTheKhronosValidator) {
  const fs::path dir = testing::temp_dir("animate_mariachi") / "out";
  const auto run = eugene("animate mariachi -o " + quoted(dir) + " --quiet", "mariachi");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out, "");
  for (const char* file :
       {"scene.glb", "eugenio.bvh", "object.json", "plan.json", "top.png", "report.json"}) {
    EXPECT_TRUE(fs::is_regular_file(dir / file)) << file;
  }
  const auto report = nlohmann::json::parse(slurp(dir / "report.json"));
  EXPECT_EQ(report["status"], "ok");
  EXPECT_EQ(report["residual_collision_frames"]["after_tuning"], 0);
  EXPECT_LE(report["actors"][0]["quality"]["grasp_error_mm"].get<double>(), 1.0);
  const auto object = nlohmann::json::parse(slurp(dir / "object.json"));
  EXPECT_EQ(object["frames"].size(), report["frames"].get<std::size_t>());

  const fs::path validator = testing::source_dir() / "tools" / "validate" / "validate-gltf.mjs";
  const int status =
      std::system(("node " + quoted(validator) + " " + quoted(dir / "scene.glb") + " >/dev/null").c_str());
  EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 0)
      << "run scripts/setup.sh to install the validator";

  // The scene's cameras travel in the GLB: a named one renders without the
  // scene file; an unknown name is refused, listing those there are.
  const auto glb = testing::gltf_json(dir / "scene.glb");
  ASSERT_EQ(glb["cameras"].size(), 1u);
  EXPECT_EQ(glb["cameras"][0]["name"], "overview");
#ifdef EUGENE_WITH_RENDERER
  const fs::path frames = testing::temp_dir("animate_mariachi_frames");
  const auto render = eugene(
      "render " + quoted(dir) + " --frames 0 --size 64x48 --camera overview -o " + quoted(frames / "ok"),
      "mariachi_render");
  EXPECT_EQ(render.status, 0) << render.err;
  EXPECT_TRUE(fs::is_regular_file(frames / "ok" / "frame_0000.png"));
  const auto unknown =
      eugene("render " + quoted(dir) + " --frames 0 --size 64x48 --camera nope -o " + quoted(frames / "bad"),
             "mariachi_render_bad");
  EXPECT_EQ(unknown.status, 65);
  EXPECT_NE(unknown.err.find("scene.glb: no camera named 'nope' (it has overview;"), std::string::npos)
      << unknown.err;
  EXPECT_FALSE(fs::exists(frames / "bad"));
#endif

  // The same scene and seed give the same files.
  const fs::path again = testing::temp_dir("animate_mariachi_again") / "out";
  ASSERT_EQ(eugene("animate mariachi -o " + quoted(again) + " --quiet", "mariachi_again").status, 0);
  for (const char* file : {"scene.glb", "eugenio.bvh", "object.json", "top.png"}) {
    EXPECT_EQ(slurp(dir / file), slurp(again / file)) << file;
  }
}

// Two people carrying a plate together do not step in unison: by default the
// second starts half a gait cycle after the first (scenes::default_gait_phase).
TEST(Animate, CarriersDoNotWalkInLockstep) {
  const fs::path dir = testing::temp_dir("animate_lockstep");
  const auto run = eugene("animate columns -o " + quoted(dir / "out") + " --quiet", "lockstep");
  ASSERT_EQ(run.status, 0) << run.err;
  auto first = mocap::read_bvh(dir / "out" / "eugene.bvh");
  auto second = mocap::read_bvh(dir / "out" / "cousin.bvh");
  ASSERT_TRUE(first && second);
  auto roles = mocap::find_roles(first->clip.skeleton);
  ASSERT_TRUE(roles) << roles.error().what();
  const int knee = roles->left_leg.knee;
  ASSERT_GE(knee, 0);
  ASSERT_EQ(first->clip.frame_count(), second->clip.frame_count());
  int apart = 0;
  for (int f = 0; f < first->clip.frame_count(); ++f) {
    const double angle =
        first->clip.frames[f].rotations[knee].angularDistance(second->clip.frames[f].rotations[knee]);
    apart += angle > core::deg_to_rad(5.0) ? 1 : 0;
  }
  // Walking, one left knee bends while the other straightens.
  EXPECT_GT(apart, first->clip.frame_count() / 2);
}

TEST(Animate, AnImpossibleTaskExitsOneWithOnlyAReport) {
  const fs::path scene = write_scene(testing::narrow_doors_yaml(1, /*sealed=*/true, 40, 5), "sealed");
  const fs::path dir = testing::temp_dir("animate_sealed") / "out";
  fs::create_directories(dir);
  std::ofstream(dir / "old.bvh") << "an earlier run";
  std::ofstream(dir / ".eugene-output") << "eugene output folder\nold.bvh\n";
  const auto run = eugene("animate " + quoted(scene) + " -o " + quoted(dir) + " --quiet", "sealed");
  EXPECT_EQ(run.status, 1) << run.err;
  EXPECT_NE(run.err.find("plan failed: no path"), std::string::npos) << run.err;
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(dir)) left.push_back(entry.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{".eugene-output", "report.json"}));
  const auto report = nlohmann::json::parse(slurp(dir / "report.json"));
  EXPECT_EQ(report["status"], "failed");
  EXPECT_EQ(report["failed_stage"], "plan");
  // No staging folder is left beside DIR.
  for (const auto& entry : fs::directory_iterator(dir.parent_path())) {
    EXPECT_EQ(entry.path().filename().string().find("eugene-partial"), std::string::npos);
  }
}

TEST(Animate, AnObjectOutOfReachIsRefusedAtLoadWithItsLine) {
  const std::string yaml = replaced(testing::narrow_doors_yaml(1), "start: {position: [-4.1, 0, 1.0]}",
                                    "start: {position: [-3.0, 0, 1.0]}");
  const fs::path scene = write_scene(yaml, "reach");
  const fs::path dir = testing::temp_dir("animate_reach") / "out";
  const auto run = eugene("animate " + quoted(scene) + " -o " + quoted(dir), "reach");
  EXPECT_EQ(run.status, 65);
  EXPECT_NE(run.err.find(scene.string() + ":"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("object: start: 'waiter' left hand is"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("outside its reach"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir));
}

// The goal is also held near the rest hold the start sets: a tray that must
// end turned a quarter turn against its carrier cannot be planned.
TEST(Animate, AGoalTurnedAgainstItsCarrierIsRefusedAtLoadWithItsLine) {
  const std::string yaml = replaced(testing::narrow_doors_yaml(1), "goal: {position: [4.7, 0, 1.0]}",
                                    "goal: {position: [4.7, 0, 1.0], rpy: [0, 0, 90]}");
  const fs::path scene = write_scene(yaml, "hold_turn");
  const fs::path dir = testing::temp_dir("animate_hold_turn") / "out";
  const auto run = eugene("animate " + quoted(scene) + " -o " + quoted(dir) + " --quiet", "hold_turn");
  EXPECT_EQ(run.status, 65);
  EXPECT_NE(run.err.find(scene.string() + ":"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("object: goal: 'waiter' holds the object turned 65"), std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_FALSE(fs::exists(dir));
}

TEST(Animate, ABadSceneIsOneLineNamingFileAndLine) {
  const fs::path scene =
      write_scene(replaced(testing::narrow_doors_yaml(1), "name: narrow_doors", "nmae: x"), "bad");
  const fs::path dir = testing::temp_dir("animate_bad") / "out";
  const auto run = eugene("animate " + quoted(scene) + " -o " + quoted(dir), "bad");
  EXPECT_EQ(run.status, 65);
  EXPECT_EQ(run.err.rfind(scene.string() + ":2: ", 0), 0u) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_FALSE(fs::exists(dir));
}

TEST(Animate, FormatsAreCheckedBeforeAnyWork) {
  const fs::path dir = testing::temp_dir("animate_formats") / "out";
  const auto unknown = eugene("animate mariachi --format obj -o " + quoted(dir), "format_obj");
  EXPECT_EQ(unknown.status, 64);
  EXPECT_NE(unknown.err.find("--format: 'obj' is not one of glb, fbx, bvh"), std::string::npos)
      << unknown.err;
#ifdef EUGENE_WITH_FBX
  // Without Blender on the PATH, FBX is refused at once, naming what to install.
  const auto no_blender = eugene("animate mariachi --format fbx -o " + quoted(dir) + " --quiet", "format_fbx",
                                 "PATH=/nonexistent ");
  EXPECT_EQ(no_blender.status, 64);
  EXPECT_NE(no_blender.err.find("FBX export needs Blender (Debian package blender)"), std::string::npos)
      << no_blender.err;
#endif
  EXPECT_FALSE(fs::exists(dir));
}

TEST(Plan, WritesThePathItsTrajectoryAndATopView) {
  const fs::path dir = testing::temp_dir("plan_mariachi");
  const auto run = eugene(
      "plan mariachi -o " + quoted(dir / "plan.json") + " --png " + quoted(dir / "top.png") + " --quiet",
      "plan");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto plan = nlohmann::json::parse(slurp(dir / "plan.json"));
  EXPECT_TRUE(plan["found"].get<bool>());
  const auto& trajectory = plan["trajectory"];
  ASSERT_GT(trajectory["frames"].get<int>(), 1);
  const auto& samples = trajectory["actors"][0]["samples"];
  EXPECT_EQ(samples.size(), trajectory["frames"].get<std::size_t>());
  EXPECT_EQ(samples.front()[3].get<double>(), 0.0);  // at rest at both ends
  EXPECT_EQ(samples.back()[3].get<double>(), 0.0);
  EXPECT_EQ(slurp(dir / "top.png").substr(1, 3), "PNG");
}

// --seed replaces the scene's seed: the plan says which it used, another
// seed gives another roadmap, and a seed that is not a number is a usage
// error (64) before any work.
TEST(Plan, SeedOptionReplacesTheScenesSeed) {
  const fs::path dir = testing::temp_dir("plan_seed");
  const auto plan_with = [&](const std::string& seed, const std::string& name) {
    return eugene("plan mariachi --seed " + seed + " -o " + quoted(dir / name) + " --quiet", "plan");
  };
  ASSERT_EQ(plan_with("7", "seven.json").status, 0);
  ASSERT_EQ(plan_with("8", "eight.json").status, 0);
  const auto seven = nlohmann::json::parse(slurp(dir / "seven.json"));
  const auto eight = nlohmann::json::parse(slurp(dir / "eight.json"));
  EXPECT_EQ(seven["seed"].get<std::uint64_t>(), 7u);
  EXPECT_EQ(eight["seed"].get<std::uint64_t>(), 8u);
  EXPECT_NE(seven["path"], eight["path"]);
  const auto bad = plan_with("7x", "bad.json");
  EXPECT_EQ(bad.status, 64);
  EXPECT_NE(bad.err.find("--seed: '7x' is not a non-negative integer"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "bad.json"));
}

}  // namespace
}  // namespace eugene
