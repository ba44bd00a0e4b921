#pragma once
// Scenes for the planner tests, written as YAML so that they go through the
// real loader. Each needs a motion library folder, which the loader only
// checks for existence: an empty temporary folder.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "scenes/scene_loader.h"
#include "tests/planning/planning_scene_yaml.h"
#include "tests/support/test_paths.h"

namespace eugene::testing {

inline scenes::Scene load_test_scene(const std::string& yaml, const std::string& dir_name) {
  const std::filesystem::path dir = temp_dir(dir_name);
  std::filesystem::create_directories(dir / "motion");
  auto scene = scenes::parse_scene(yaml, dir / "scene.yaml");
  EXPECT_TRUE(scene) << scene.error().what();
  return scene ? *scene : scenes::Scene{};
}

}  // namespace eugene::testing
