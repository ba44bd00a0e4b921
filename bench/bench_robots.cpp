// Robots from URDF (robots/): loading a URDF file (tinyxml2 checks, then
// urdfdom, mesh paths resolved, meshes not read) and forward kinematics of
// every link. The reference robots come from ../shared/assets-ref/robots
// (PR2: 82 links, 20 DOF; UR5: 11 links, 6 DOF; JVRC-1: 60 links, 34 DOF);
// the hand-written test arm (tests/data/urdf) runs without it.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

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
  const fs::path arm = fs::path(EUGENE_SOURCE_DIR) / "tests/data/urdf" /
                       (name == "six_r_arm" ? "six_r_arm.urdf" : "two_link_arm.urdf");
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

BENCHMARK_CAPTURE(load, pr2, std::string("pr2"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, ur5, std::string("ur5"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, jvrc1, std::string("jvrc1"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(forward_kinematics, pr2, std::string("pr2"));
BENCHMARK_CAPTURE(forward_kinematics, ur5, std::string("ur5"));
BENCHMARK_CAPTURE(forward_kinematics, jvrc1, std::string("jvrc1"));
BENCHMARK_CAPTURE(forward_kinematics, test_arm, std::string("arm"));

}  // namespace
