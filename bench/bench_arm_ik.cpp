// Analytic 7-DOF arm IK (kinematics/arm_ik.h): solves per second on one core.
// The chain is the mannequin's left arm (1.75 m stature, tools/gaitgen) with
// the default limits of kinematics/arm_skeleton.h; targets come from forward
// kinematics of random configurations within the limits.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "core/rng.h"
#include "kinematics/arm_ik.h"

namespace {

using namespace eugene;
using kinematics::ArmChain;
using kinematics::Vec3;

ArmChain mannequin_left_arm() {
  const double h = 1.75;
  ArmChain c;
  c.shoulder = Vec3(0, 0.1145 * h, 0.008 * h);
  c.upper_arm = Vec3(0, 0.186 * h, 0);
  c.forearm = Vec3(0, 0.146 * h, 0);
  c.hand = Vec3(0, 0.108 * h, 0);
  c.elbow_axis = -Vec3::UnitZ();
  // What make_skeleton_arm derives from assets/mannequin/mannequin.yaml.
  const double alpha = std::atan2(std::sin(core::deg_to_rad(60.0)), std::sin(core::deg_to_rad(30.0)));
  c.shoulder_limit = {Vec3::UnitY(), Vec3(std::cos(alpha), std::sin(alpha), 0),
                      std::acos(-std::sin(core::deg_to_rad(60.0)) * std::cos(alpha)), core::deg_to_rad(-90.0),
                      core::deg_to_rad(70.0)};
  c.wrist_limit = {Vec3::UnitY(), Vec3::UnitY(), core::deg_to_rad(70.0), core::deg_to_rad(-80.0),
                   core::deg_to_rad(80.0)};
  return c;
}

struct Case {
  core::Transform target;
  double swivel;  // of the configuration that produced the target [rad]
};

const std::vector<Case>& cases() {
  static const std::vector<Case> all = [] {
    const ArmChain chain = mannequin_left_arm();
    core::Rng rng(2000);
    std::vector<Case> out;
    for (int i = 0; i < 4096; ++i) {
      const kinematics::ArmConfiguration q = kinematics::random_arm_configuration(chain, rng);
      Vec3 elbow, wrist;
      const core::Transform t =
          kinematics::arm_forward_kinematics(chain, q.shoulder, q.elbow_angle, q.wrist, &elbow, &wrist);
      out.push_back({t, kinematics::swivel_of(chain, elbow, wrist)});
    }
    return out;
  }();
  return all;
}

// Closed form at a given φ (elbow, shoulder, wrist, plus the limit check at φ).
void BM_SolveAtSwivel(benchmark::State& state) {
  const ArmChain chain = mannequin_left_arm();
  const auto& all = cases();
  std::size_t i = 0;
  for (auto _ : state) {
    const Case& c = all[i++ & 4095];
    benchmark::DoNotOptimize(kinematics::solve_arm_ik_at_swivel(chain, c.target, c.swivel));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SolveAtSwivel);

// solve_arm_ik preferring the previous frame's φ: feasible, so no roots needed.
void BM_SolvePreferFeasible(benchmark::State& state) {
  const ArmChain chain = mannequin_left_arm();
  const auto& all = cases();
  std::size_t i = 0;
  for (auto _ : state) {
    const Case& c = all[i++ & 4095];
    benchmark::DoNotOptimize(kinematics::solve_arm_ik(chain, c.target, c.swivel));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SolvePreferFeasible);

// solve_arm_ik preferring elbow-down (φ = 0): the feasible set is computed
// whenever φ = 0 violates a limit.
void BM_SolvePreferElbowDown(benchmark::State& state) {
  const ArmChain chain = mannequin_left_arm();
  const auto& all = cases();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(kinematics::solve_arm_ik(chain, all[i++ & 4095].target, 0.0));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SolvePreferElbowDown);

// The full feasible swivel set (all limit roots and arcs) for every target.
void BM_FeasibleSwivel(benchmark::State& state) {
  const ArmChain chain = mannequin_left_arm();
  const auto& all = cases();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(kinematics::feasible_swivel(chain, all[i++ & 4095].target));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FeasibleSwivel);

}  // namespace
