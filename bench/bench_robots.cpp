// Robots from URDF (robots/): loading a URDF file (tinyxml2 checks, then
// urdfdom, mesh paths resolved, meshes not read) and forward kinematics of
// every link. The reference robots come from ../shared/assets-ref/robots
// (PR2: 82 links, 20 DOF; UR5: 11 links, 6 DOF; JVRC-1: 60 links, 34 DOF);
// the hand-written test arms (tests/data/urdf) run without it; and the
// closed-form 6R and 7R arm IK.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "kinematics/six_r_ik.h"
#include "robots/arm_chain.h"
#include "robots/forward_kinematics.h"
#include "robots/urdf_loader.h"

namespace {

namespace fs = std::filesystem;
using namespace eugene;

struct RobotFile {
  fs::path urdf;
  fs::path folder;  // search path
};

RobotFile robot_file(const std::string& name) {
  const fs::path robots = fs::path(EUGENE_SOURCE_DIR) / "../shared/assets-ref/robots";
  if (name == "pr2") return {robots / "pr2/robots/pr2_description/urdf/pr2.urdf", robots / "pr2"};
  if (name == "ur5") return {robots / "ur5/robots/ur_description/urdf/ur5_robot.urdf", robots / "ur5"};
  if (name == "jvrc1") return {robots / "jvrc1/urdf/jvrc1.urdf", robots / "jvrc1"};
  const fs::path arm =
      fs::path(EUGENE_SOURCE_DIR) / "tests/data/urdf" /
      (name == "six_r_arm" || name == "seven_r_arm" ? name + ".urdf" : std::string("two_link_arm.urdf"));
  return {arm, arm.parent_path()};
}

void load(benchmark::State& state, const std::string& name) {
  const RobotFile file = robot_file(name);
  if (!fs::exists(file.urdf)) return state.SkipWithError("needs ../shared/assets-ref/robots");
  for (auto _ : state) {
    auto model = robots::load_urdf(file.urdf, {.search_path = {file.folder}});
    if (!model) return state.SkipWithError(model.error().what().c_str());
    benchmark::DoNotOptimize(model->links.data());
  }
  state.SetLabel("bytes " + std::to_string(fs::file_size(file.urdf)));
}

void forward_kinematics(benchmark::State& state, const std::string& name) {
  const RobotFile file = robot_file(name);
  if (!fs::exists(file.urdf)) return state.SkipWithError("needs ../shared/assets-ref/robots");
  auto model = robots::load_urdf(file.urdf, {.search_path = {file.folder}});
  if (!model) return state.SkipWithError(model.error().what().c_str());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::VectorXd> configurations;
  const Eigen::VectorXd lower = model->lower_limits(), upper = model->upper_limits();
  for (int i = 0; i < 256; ++i) {
    Eigen::VectorXd q(model->dof_count());
    for (int d = 0; d < q.size(); ++d)
      q[d] = std::isfinite(lower[d]) ? lower[d] + unit(rng) * (upper[d] - lower[d]) : 6.0 * unit(rng) - 3.0;
    configurations.push_back(q);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    auto poses = robots::link_poses(*model, configurations[i++ % configurations.size()]);
    benchmark::DoNotOptimize(poses.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::to_string(model->links.size()) + " links");
}

// Closed-form 6R IK (kinematics/six_r_ik.h): the UR5's base_link → tool0, or
// the test arm; targets are tool frames of random configurations.
void six_r_ik(benchmark::State& state, const std::string& name, bool nearest) {
  const RobotFile file = robot_file(name);
  if (!fs::exists(file.urdf)) return state.SkipWithError("needs ../shared/assets-ref/robots");
  auto model = robots::load_urdf(file.urdf, {.search_path = {file.folder}});
  if (!model) return state.SkipWithError(model.error().what().c_str());
  const bool ur5 = name == "ur5";
  auto chain = robots::arm_chain(*model, ur5 ? "base_link" : "base", ur5 ? "tool0" : "tool");
  if (!chain) return state.SkipWithError(chain.error().what().c_str());
  auto arm = robots::six_r_arm(*model, *chain);
  if (!arm) return state.SkipWithError(arm.error().what().c_str());
  auto ik = kinematics::SixRIk::make(*arm);
  if (!ik) return state.SkipWithError(ik.error().what().c_str());
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  std::vector<core::Transform> targets;
  std::vector<kinematics::SixJoints> near;
  for (int i = 0; i < 1024; ++i) {
    kinematics::SixJoints q;
    for (double& value : q) value = angle(rng);
    targets.push_back(ik->forward(q));
    kinematics::SixJoints nudged = q;
    for (double& value : nudged) value += 0.01;
    near.push_back(nudged);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % targets.size();
    if (nearest) {
      benchmark::DoNotOptimize(ik->solve_nearest(targets[k], near[k]));
    } else {
      benchmark::DoNotOptimize(ik->solve_all(targets[k]));
    }
  }
  state.SetItemsProcessed(state.iterations());
}

// The PR2-family 7R IK with its free upper-arm roll (kinematics/seven_r_ik.h):
// the PR2's right arm, or the test arm. `informed`: the previous
// configuration is 0.01 rad from the target's (following a path); otherwise
// it is the middle of the limits and the roll is searched far.
void seven_r_ik(benchmark::State& state, const std::string& name, bool informed) {
  const RobotFile file = robot_file(name);
  if (!fs::exists(file.urdf)) return state.SkipWithError("needs ../shared/assets-ref/robots");
  auto model = robots::load_urdf(file.urdf, {.search_path = {file.folder}});
  if (!model) return state.SkipWithError(model.error().what().c_str());
  const bool pr2 = name == "pr2";
  auto chain =
      robots::arm_chain(*model, pr2 ? "torso_lift_link" : "torso", pr2 ? "r_gripper_tool_frame" : "tool");
  if (!chain) return state.SkipWithError(chain.error().what().c_str());
  auto arm = robots::seven_r_arm(*model, *chain);
  if (!arm) return state.SkipWithError(arm.error().what().c_str());
  auto ik = kinematics::SevenRIk::make(*arm);
  if (!ik) return state.SkipWithError(ik.error().what().c_str());
  std::mt19937_64 rng(13);
  std::vector<core::Transform> targets;
  std::vector<kinematics::SevenJoints> previous;
  kinematics::SevenJoints middle{};
  for (std::size_t j = 0; j < 7; ++j)
    middle[j] = std::isfinite(arm->lower[j]) ? (arm->lower[j] + arm->upper[j]) / 2 : 0.0;
  for (int i = 0; i < 1024; ++i) {
    kinematics::SevenJoints q;
    for (std::size_t j = 0; j < 7; ++j) {
      const double lower = std::max(arm->lower[j], -3.0), upper = std::min(arm->upper[j], 3.0);
      q[j] = std::uniform_real_distribution<double>(lower, upper)(rng);
    }
    targets.push_back(ik->forward(q));
    kinematics::SevenJoints nudged = q;
    for (double& value : nudged) value += 0.01;
    previous.push_back(informed ? nudged : middle);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % targets.size();
    benchmark::DoNotOptimize(ik->solve_nearest(targets[k], previous[k]));
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK_CAPTURE(load, pr2, std::string("pr2"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, ur5, std::string("ur5"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, jvrc1, std::string("jvrc1"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(forward_kinematics, pr2, std::string("pr2"));
BENCHMARK_CAPTURE(forward_kinematics, ur5, std::string("ur5"));
BENCHMARK_CAPTURE(forward_kinematics, jvrc1, std::string("jvrc1"));
BENCHMARK_CAPTURE(forward_kinematics, test_arm, std::string("arm"));
BENCHMARK_CAPTURE(six_r_ik, ur5_nearest, std::string("ur5"), true);
BENCHMARK_CAPTURE(six_r_ik, ur5_all, std::string("ur5"), false);
BENCHMARK_CAPTURE(six_r_ik, test_arm_nearest, std::string("six_r_arm"), true);
BENCHMARK_CAPTURE(seven_r_ik, pr2_following, std::string("pr2"), true);
BENCHMARK_CAPTURE(seven_r_ik, pr2_uninformed, std::string("pr2"), false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(seven_r_ik, test_arm_following, std::string("seven_r_arm"), true);

}  // namespace
