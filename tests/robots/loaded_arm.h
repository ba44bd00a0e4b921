#pragma once
// A robot arm read from a URDF and prepared for one of the closed-form IK
// solvers, for the 6R and 7R tests.

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "robots/arm_chain.h"
#include "robots/urdf_loader.h"

namespace eugene::robots {

template <class Ik>
struct LoadedArm {
  RobotModel model;
  ArmChain chain;
  Ik ik;
};

// `arm_of` is six_r_arm or seven_r_arm; a failure at any step fails the test.
template <class Ik, class ArmOf>
LoadedArm<Ik> load_arm(const std::filesystem::path& urdf,
                       const std::vector<std::filesystem::path>& search_path, const std::string& base,
                       const std::string& tip, ArmOf arm_of) {
  auto model = load_urdf(urdf, {.search_path = search_path});
  EXPECT_TRUE(model) << model.error().what();
  auto chain = arm_chain(*model, base, tip);
  EXPECT_TRUE(chain) << chain.error().what();
  auto arm = arm_of(*model, *chain);
  EXPECT_TRUE(arm) << arm.error().what();
  auto ik = Ik::make(*arm);
  EXPECT_TRUE(ik) << ik.error().what();
  return {*model, *chain, *ik};
}

}  // namespace eugene::robots
