#include "scenes/scene_loader.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/files.h"
#include "tests/support/test_paths.h"

namespace eugene::scenes {
namespace {

namespace fs = std::filesystem;

class SceneLoader : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::temp_dir("scene_loader");
    fs::create_directories(dir_ / "motion");
    const auto text = core::read_file(testing::test_data("scenes/two_rooms.yaml"), 1 << 20);
    ASSERT_TRUE(text);
    base_ = *text;
  }

  // The base scene with one line replaced (or appended when `from` is empty).
  std::string with(const std::string& from, const std::string& to) const {
    std::string text = base_;
    if (from.empty()) return text + to;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  }

  core::Result<Scene> load(const std::string& text) const { return parse_scene(text, dir_ / "scene.yaml"); }

  // Expects an error "file:LINE: KEY: REASON..." and returns it.
  std::string expect_error(const std::string& text, int line, const std::string& start) const {
    auto scene = load(text);
    EXPECT_FALSE(scene);
    if (scene) return {};
    const std::string what = scene.error().what();
    EXPECT_EQ(scene.error().code, core::ErrorCode::kBadInput);
    const std::string prefix = (dir_ / "scene.yaml").string() + ":" + std::to_string(line) + ": " + start;
    EXPECT_EQ(what.rfind(prefix, 0), 0u) << "got      " << what << "\n  expected to start with " << prefix;
    return what;
  }

  fs::path dir_;
  std::string base_;
};

TEST_F(SceneLoader, ReadsEveryPartInSiUnits) {
  auto scene = load(base_);
  ASSERT_TRUE(scene) << scene.error().what();
  EXPECT_EQ(scene->name, "two_rooms");
  EXPECT_EQ(scene->seed, 7u);
  ASSERT_EQ(scene->environment.size(), 5u);
  const auto& wall = std::get<Box>(scene->environment[0].shape);
  EXPECT_DOUBLE_EQ(wall.half_extents.x(), 4.0);
  EXPECT_DOUBLE_EQ(scene->environment[0].pose.translation().z(), 1.25);
  ASSERT_EQ(scene->actors.size(), 1u);
  const Actor& waiter = scene->actors[0];
  EXPECT_NEAR(waiter.limits.max_turn_rate, core::deg_to_rad(60), 1e-12);
  EXPECT_DOUBLE_EQ(waiter.goal.x, 3.0);
  EXPECT_TRUE(scene->object.keep_horizontal);
  ASSERT_EQ(scene->object.grasps.size(), 2u);
  EXPECT_EQ(scene->object.grasps[1].hand, Hand::kRight);
  EXPECT_DOUBLE_EQ(scene->object.grasps[1].frame.translation().y(), -0.15);
  EXPECT_EQ(scene->planning.stop_after, 100);
  ASSERT_EQ(scene->cameras.size(), 1u);
}

TEST_F(SceneLoader, CentimetreFilesAreScaledToMetres) {
  const std::string text =
      "format: eugene-scene/1\nunits: cm\n"
      "environment:\n  - {name: table, box: {size: [120, 80, 75]}, pose: {position: [300, 0, 37.5]}}\n"
      "actors:\n  - name: a\n    motion_library: motion\n    radius: 30\n    height: 180\n"
      "    limits: {max_speed: 120}\n    start: [0, 0, 0]\n    goal: [600, 0, 0]\n"
      "object:\n  name: tray\n  parts: [{sphere: {radius: 10}}]\n"
      "  start: {position: [40, 0, 100]}\n  goal: {position: [640, 0, 100]}\n"
      "  grasps: [{actor: a, hand: left, frame: {position: [0, 10, 0]}}]\n";
  auto scene = load(text);
  ASSERT_TRUE(scene) << scene.error().what();
  EXPECT_DOUBLE_EQ(std::get<Box>(scene->environment[0].shape).half_extents.x(), 0.6);
  EXPECT_DOUBLE_EQ(scene->environment[0].pose.translation().x(), 3.0);
  EXPECT_DOUBLE_EQ(scene->actors[0].radius, 0.3);
  EXPECT_DOUBLE_EQ(scene->actors[0].limits.max_speed, 1.2);
  EXPECT_DOUBLE_EQ(scene->actors[0].goal.x, 6.0);
  EXPECT_DOUBLE_EQ(std::get<Sphere>(scene->object.parts[0].shape).radius, 0.1);
  EXPECT_DOUBLE_EQ(scene->object.grasps[0].frame.translation().y(), 0.1);
}

TEST_F(SceneLoader, UnknownKeyIsNamedWithItsLine) {
  expect_error(with("seed: 7", "seed: 7\nspeed: 3"), 7, "speed: unknown key");
  expect_error(with("radius: 0.3\n", "radius: 0.3\n    colour: red\n"), 28, "actors[0].colour: unknown key");
}

TEST_F(SceneLoader, WrongTypesMissingFieldsAndNonFiniteNumbers) {
  expect_error(with("fps: 30", "fps: fast"), 5, "fps: expected a number, got 'fast'");
  expect_error(with("fps: 30", "fps: .inf"), 5, "fps: expected a number, got '.inf'");
  expect_error(with("fps: 30", "fps: nan"), 5, "fps: 'nan' is not finite");
  expect_error(with("fps: 30", "fps: 1e400"), 5, "fps: '1e400' is out of range");
  expect_error(with("seed: 7", "seed: 7.5"), 6, "seed: expected a whole number");
  expect_error(with("    start: [-3, 0, 0]\n", ""), 24, "actors[0].start: missing required field");
  expect_error(with("radius: 0.3", "radius: -0.3"), 27, "actors[0].radius: is -0.3, outside 0.05 .. 5 m");
  expect_error(with("size: [0.4, 0.3, 0.02]", "size: [0.4, 0.3]"), 35,
               "object.parts[0].box.size: expected a list of 3");
  expect_error(with("hand: right", "hand: third"), 41, "object.grasps[1].hand: expected left or right");
  expect_error(with("actor: waiter, hand: right", "actor: cook, hand: right"), 41,
               "object.grasps[1].actor: no actor named 'cook'");
  expect_error(with("format: eugene-scene/1", "format: other/2"), 2, "format: expected eugene-scene/1");
}

TEST_F(SceneLoader, ShapesNeedExactlyOneKind) {
  expect_error(with("    cylinder: {radius: 0.2, height: 2.5}\n",
                    "    cylinder: {radius: 0.2, height: 2.5}\n    sphere: {radius: 1}\n"),
               22, "environment[4].sphere: a body has one shape");
  expect_error(with("    box: {size: [8, 0.1, 2.5]}\n    pose: {position: [0, -2, 1.25]}\n",
                    "    pose: {position: [0, -2, 1.25]}\n"),
               8, "environment[0].box: missing shape");
}

TEST_F(SceneLoader, DuplicateNamesAreRefused) {
  expect_error(with("name: column", "name: wall_north"), 20,
               "environment[4].name: 'wall_north' is used twice");
  // Exports name joints "<actor>:<joint>" and put cameras beside every node.
  expect_error(with("name: waiter", "name: \"wait:er\""), 24, "actors[0].name: must not contain ':'");
  expect_error(with("name: overview,", "name: column,"), 46,
               "cameras[0].name: 'column' is taken (by another node of the export) or contains ':'");
  expect_error(with("", "  - {name: overview, eye: [1, 1, 1], target: [0, 0, 1]}\n"), 47,
               "cameras[1].name: 'overview' is taken");
}

TEST_F(SceneLoader, ACameraLooksSomewhere) {
  expect_error(with("eye: [0, -6, 4], target: [0, 0, 1]", "eye: [0, 0, 1], target: [0, 0, 1]"), 46,
               "cameras[0].target: is the eye: nothing to look at");
}

TEST_F(SceneLoader, StartOrGoalInCollisionNamesBothBodies) {
  expect_error(with("start: [-3, 0, 0]", "start: [-2, 1, 0]"), 24,
               "actors[0].start: actor 'waiter' collides with 'column'");
  expect_error(with("goal: {position: [3.4, 0, 1.0]}", "goal: {position: [0, 1.2, 1.0]}"), 33,
               "object.goal: object 'tray' (part 'object.parts[0]') collides with 'divider_right'");
}

TEST_F(SceneLoader, KeepHorizontalRefusesTiltedStart) {
  expect_error(
      with("start: {position: [-2.6, 0, 1.0]}", "start: {position: [-2.6, 0, 1.0], rpy: [10, 0, 0]}"), 36,
      "object.start: keep_horizontal needs zero roll and pitch");
}

TEST_F(SceneLoader, AliasesAreRefusedBeforeExpansion) {
  const std::string bomb =
      "format: eugene-scene/1\na: &a [x, x, x, x, x, x, x, x]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a]\n"
      "c: [*b, *b, *b, *b, *b, *b, *b, *b]\n";
  auto scene = load(bomb);
  ASSERT_FALSE(scene);
  EXPECT_NE(scene.error().what().find(":3: YAML aliases are not allowed"), std::string::npos)
      << scene.error().what();
}

TEST_F(SceneLoader, DepthAndNodeCountAreBounded) {
  std::string deep = "format: eugene-scene/1\nx: ";
  for (int i = 0; i < 100; ++i) deep += "[";
  for (int i = 0; i < 100; ++i) deep += "]";
  auto scene = load(deep);
  ASSERT_FALSE(scene);
  EXPECT_NE(scene.error().what().find("nested deeper than 32"), std::string::npos) << scene.error().what();

  SceneLoadOptions tight;
  tight.limits.max_nodes = 50;
  auto big = parse_scene(base_, dir_ / "scene.yaml", tight);
  ASSERT_FALSE(big);
  EXPECT_NE(big.error().what().find("more than 50 YAML nodes"), std::string::npos);
}

TEST_F(SceneLoader, SyntaxErrorsCarryTheirLine) {
  auto scene = load("format: eugene-scene/1\nactors: [\n  {name: a\n");
  ASSERT_FALSE(scene);
  EXPECT_NE(scene.error().what().find("YAML syntax"), std::string::npos) << scene.error().what();
  EXPECT_EQ(scene.error().code, core::ErrorCode::kBadInput);
}

TEST_F(SceneLoader, EmptyFileAndMissingMotionLibrary) {
  auto empty = load("");
  ASSERT_FALSE(empty);
  EXPECT_NE(empty.error().what().find("empty scene file"), std::string::npos);
  expect_error(with("motion_library: motion", "motion_library: nowhere"), 26,
               "actors[0].motion_library: folder");
}

TEST_F(SceneLoader, MeshesResolveRelativeToTheSceneAndThroughTheSearchPath) {
  const fs::path models = dir_ / "models" / "crate" / "meshes";
  fs::create_directories(models);
  std::ofstream(models / "crate.obj")
      << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n";
  const std::string crate =
      "  - name: crate\n    mesh: {file: model://crate/meshes/crate.obj, scale: 0.5}\n"
      "    pose: {position: [2, -1.5, 0]}\n";
  std::string text = with("actors:\n", crate + "actors:\n");
  text = with("", "");  // keep base intact for the next check
  text = base_;
  text.replace(text.find("actors:\n"), 8, crate + "actors:\n");
  SceneLoadOptions options;
  options.search_path.push_back(dir_ / "models");
  auto scene = parse_scene(text, dir_ / "scene.yaml", options);
  ASSERT_TRUE(scene) << scene.error().what();
  const auto& mesh = std::get<TriangleMesh>(scene->environment.back().shape);
  EXPECT_EQ(mesh.triangles.size(), 4u);
  EXPECT_NEAR(bounds(mesh).extents().x(), 0.5, 1e-12);

  auto missing = parse_scene(text, dir_ / "scene.yaml");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().what().find("not found in the search path"), std::string::npos);
}

}  // namespace
}  // namespace eugene::scenes
