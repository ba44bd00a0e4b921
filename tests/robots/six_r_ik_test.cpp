// The closed-form 6R IK (kinematics/six_r_ik.h) on arms read from URDF: the
// test arm of tests/data and the UR5 of ../shared. Targets are tool frames of
// random configurations within the limits, so every one is reachable.

#include "kinematics/six_r_ik.h"

#include <cmath>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "robots/forward_kinematics.h"
#include "robots/urdf_loader.h"
#include "tests/robots/loaded_arm.h"
#include "tests/support/test_paths.h"

namespace eugene::robots {
namespace {

namespace fs = std::filesystem;
using kinematics::SixJoints;
using kinematics::SixRIk;

using Arm = LoadedArm<SixRIk>;

Arm load(const fs::path& urdf, const std::vector<fs::path>& search_path, const std::string& base,
         const std::string& tip) {
  return load_arm<SixRIk>(urdf, search_path, base, tip, [](const RobotModel& model, const ArmChain& chain) {
    return six_r_arm(model, chain);
  });
}

Arm test_arm() { return load(testing::test_data("urdf/six_r_arm.urdf"), {}, "base", "tool"); }

SixJoints random_joints(const SixRIk& ik, std::mt19937_64& rng) {
  SixJoints q{};
  for (int i = 0; i < 6; ++i) {
    const double lower = std::max(ik.arm().lower[i], -2 * core::kPi),
                 upper = std::min(ik.arm().upper[i], 2 * core::kPi);
    q[i] = std::uniform_real_distribution<double>(lower, upper)(rng);
  }
  return q;
}

double position_error(const core::Transform& a, const core::Transform& b) {
  return (a.translation() - b.translation()).norm();
}
double rotation_error(const core::Transform& a, const core::Transform& b) {
  return (a.linear() - b.linear()).cwiseAbs().maxCoeff();
}

TEST(SixRIk, ItsForwardKinematicsIsTheRobots) {
  const Arm arm = test_arm();
  std::mt19937_64 rng(1);
  for (int sample = 0; sample < 1000; ++sample) {
    const SixJoints q = random_joints(arm.ik, rng);
    Eigen::VectorXd configuration = Eigen::VectorXd::Zero(arm.model.dof_count());
    for (int i = 0; i < 6; ++i)
      configuration[arm.chain.dofs[static_cast<std::size_t>(i)]] = q[static_cast<std::size_t>(i)];
    const auto poses = link_poses(arm.model, configuration);
    const core::Transform tool = poses[static_cast<std::size_t>(arm.model.link_index("base"))].inverse() *
                                 poses[static_cast<std::size_t>(arm.model.link_index("tool"))];
    ASSERT_LE(position_error(arm.ik.forward(q), tool), 1e-12);
    ASSERT_LE(rotation_error(arm.ik.forward(q), tool), 1e-12);
  }
}

// 100,000 reachable poses: every one solved, every solution reaching it within
// 1e-9 m, and the configuration that made the pose among the solutions
// (away from the wrist and elbow singularities, where solutions merge).
void round_trips(const Arm& arm, int samples) {
  std::mt19937_64 rng(20261225);
  double worst_position = 0.0, worst_rotation = 0.0;
  int solved = 0, recovered = 0, regular = 0;
  for (int sample = 0; sample < samples; ++sample) {
    const SixJoints q = random_joints(arm.ik, rng);
    const core::Transform target = arm.ik.forward(q);
    const std::vector<SixJoints> solutions = arm.ik.solve_all(target, q);
    solved += !solutions.empty();
    for (const SixJoints& s : solutions) {
      const core::Transform reached = arm.ik.forward(s);
      worst_position = std::max(worst_position, position_error(reached, target));
      worst_rotation = std::max(worst_rotation, rotation_error(reached, target));
    }
    if (std::abs(std::sin(q[4])) < 1e-3 || std::abs(std::sin(q[2])) < 1e-3) continue;
    ++regular;
    const auto nearest = arm.ik.solve_nearest(target, q);
    if (!nearest) continue;
    double distance = 0.0;
    for (int i = 0; i < 6; ++i)
      distance = std::max(distance,
                          std::abs((*nearest)[static_cast<std::size_t>(i)] - q[static_cast<std::size_t>(i)]));
    recovered += distance < 1e-6;
  }
  EXPECT_EQ(solved, samples);
  EXPECT_EQ(recovered, regular);
  EXPECT_GT(regular, samples * 9 / 10);
  std::ostringstream figures;
  figures << solved << " solved, " << recovered << " of " << regular << " regular recovered, worst "
          << std::scientific << worst_position << " m, " << worst_rotation;
  ::testing::Test::RecordProperty("round_trips", figures.str());
  EXPECT_LE(worst_position, 1e-9) << "[m]";
  EXPECT_LE(worst_rotation, 1e-9);
}

TEST(SixRIk, TestArmSolvesEveryReachablePose) { round_trips(test_arm(), 100'000); }

TEST(SixRIk, Ur5SolvesEveryReachablePose) {
  EUGENE_REQUIRE_SHARED();
  const fs::path robots = testing::shared_dir() / "assets-ref/robots/ur5";
  round_trips(load(robots / "robots/ur_description/urdf/ur5_robot.urdf", {robots}, "base_link", "tool0"),
              100'000);
}

TEST(SixRIk, AGenericPoseHasEightBranches) {
  const Arm arm = test_arm();
  const SixJoints q{0.4, -1.1, 1.3, -0.7, 1.2, 0.5};
  const std::vector<SixJoints> solutions = arm.ik.solve_all(arm.ik.forward(q), q);
  ASSERT_EQ(solutions.size(), 8u);
  for (std::size_t a = 0; a < solutions.size(); ++a) {
    for (std::size_t b = a + 1; b < solutions.size(); ++b) {
      double difference = 0.0;
      for (int i = 0; i < 6; ++i)
        difference =
            std::max(difference, std::abs(std::remainder(solutions[a][static_cast<std::size_t>(i)] -
                                                             solutions[b][static_cast<std::size_t>(i)],
                                                         2 * core::kPi)));
      EXPECT_GT(difference, 1e-3) << "branches " << a << " and " << b << " coincide";
    }
  }
}

TEST(SixRIk, APoseOutOfReachHasNoSolution) {
  const Arm arm = test_arm();
  core::Transform far = core::Transform::Identity();
  far.translation() = core::Vec3(3.0, 0.0, 0.5);
  EXPECT_TRUE(arm.ik.solve_all(far).empty());
  EXPECT_FALSE(arm.ik.solve_nearest(far, {}));
}

TEST(SixRIk, ANonFiniteTargetHasNoSolution) {
  const Arm arm = test_arm();
  core::Transform bad = arm.ik.forward({0.4, -1.1, 1.3, -0.7, 1.2, 0.5});
  bad.translation().x() = std::nan("");
  EXPECT_TRUE(arm.ik.solve_all(bad).empty());
}

TEST(SixRIk, FollowingAPathKeepsTheBranch) {
  const Arm arm = test_arm();
  SixJoints previous{0.4, -1.1, 1.3, -0.7, 1.2, 0.5};
  double largest_step = 0.0;
  for (int step = 1; step <= 300; ++step) {
    SixJoints q = {0.4 + 0.004 * step, -1.1 + 0.002 * step, 1.3 - 0.001 * step, -0.7,
                   1.2 + 0.003 * step, 0.5 - 0.01 * step};
    const auto solved = arm.ik.solve_nearest(arm.ik.forward(q), previous);
    ASSERT_TRUE(solved) << "step " << step;
    for (int i = 0; i < 6; ++i)
      largest_step = std::max(largest_step, std::abs((*solved)[static_cast<std::size_t>(i)] -
                                                     previous[static_cast<std::size_t>(i)]));
    previous = *solved;
  }
  EXPECT_LT(largest_step, 0.011);  // the path's own largest joint step is 0.01 rad
}

TEST(SixRIk, AnArmOfAnotherFamilyIsRefusedWithTheReason) {
  auto model = load_urdf(testing::test_data("urdf/two_link_arm.urdf"));
  ASSERT_TRUE(model);
  auto chain = arm_chain(*model, "base", "finger");
  ASSERT_FALSE(chain);  // the finger mimics the slide
  EXPECT_NE(chain.error().message.find("mimic"), std::string::npos);
  chain = arm_chain(*model, "base", "hand");
  ASSERT_TRUE(chain);
  auto arm = six_r_arm(*model, *chain);
  ASSERT_FALSE(arm);
  EXPECT_NE(arm.error().message.find("3 movable joints, not 6"), std::string::npos);

  kinematics::SixRArm bent = test_arm().ik.arm();
  bent.axis[2] = Eigen::AngleAxisd(0.1, core::Vec3::UnitX()) * bent.axis[2];
  auto refused = SixRIk::make(bent);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("joint 3 is not parallel to joint 2"), std::string::npos);
}

}  // namespace
}  // namespace eugene::robots
