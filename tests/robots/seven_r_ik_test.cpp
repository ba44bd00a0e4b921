// The closed-form 7R IK with a free upper-arm roll (kinematics/seven_r_ik.h)
// on arms read from URDF: the test arm of tests/data and the PR2's right arm
// from ../shared. Targets are tool frames of random configurations within the
// limits, so every one is reachable.

#include "kinematics/seven_r_ik.h"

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
using kinematics::SevenJoints;
using kinematics::SevenRIk;

using Arm = LoadedArm<SevenRIk>;

Arm load(const fs::path& urdf, const std::vector<fs::path>& search_path, const std::string& base,
         const std::string& tip) {
  return load_arm<SevenRIk>(urdf, search_path, base, tip, [](const RobotModel& model, const ArmChain& chain) {
    return seven_r_arm(model, chain);
  });
}

Arm test_arm() { return load(testing::test_data("urdf/seven_r_arm.urdf"), {}, "torso", "tool"); }

Arm pr2_right_arm() {
  const fs::path pr2 = testing::shared_dir() / "assets-ref/robots/pr2";
  return load(pr2 / "robots/pr2_description/urdf/pr2.urdf", {pr2}, "torso_lift_link", "r_gripper_tool_frame");
}

SevenJoints random_joints(const SevenRIk& ik, std::mt19937_64& rng) {
  SevenJoints q{};
  for (std::size_t i = 0; i < 7; ++i) {
    const double lower = std::max(ik.arm().lower[i], -core::kPi),
                 upper = std::min(ik.arm().upper[i], core::kPi);
    q[i] = std::uniform_real_distribution<double>(lower, upper)(rng);
  }
  return q;
}

// The middle of every limit range (0 for a continuous joint): a reference
// that knows nothing of the pose.
SevenJoints middle(const SevenRIk& ik) {
  SevenJoints q{};
  for (std::size_t i = 0; i < 7; ++i)
    q[i] = std::isfinite(ik.arm().lower[i]) ? (ik.arm().lower[i] + ik.arm().upper[i]) / 2 : 0.0;
  return q;
}

TEST(SevenRIk, ItsForwardKinematicsIsTheRobots) {
  const Arm arm = test_arm();
  std::mt19937_64 rng(3);
  for (int sample = 0; sample < 1000; ++sample) {
    const SevenJoints q = random_joints(arm.ik, rng);
    Eigen::VectorXd configuration = Eigen::VectorXd::Zero(arm.model.dof_count());
    for (std::size_t i = 0; i < 7; ++i) configuration[arm.chain.dofs[i]] = q[i];
    const auto poses = link_poses(arm.model, configuration);
    const core::Transform tool = poses[static_cast<std::size_t>(arm.model.link_index("tool"))];
    ASSERT_TRUE(arm.ik.forward(q).isApprox(tool, 1e-12));
  }
}

// 100,000 reachable poses from a reference that knows nothing of them: every
// one solved within 1e-9 m, and at the roll that made a pose the solutions
// include the configuration that made it.
void round_trips(const Arm& arm, int samples) {
  std::mt19937_64 rng(20261225);
  const SevenJoints reference = middle(arm.ik);
  double worst_position = 0.0, worst_rotation = 0.0;
  int solved = 0, recovered = 0;
  for (int sample = 0; sample < samples; ++sample) {
    const SevenJoints q = random_joints(arm.ik, rng);
    const core::Transform target = arm.ik.forward(q);
    if (const auto solution = arm.ik.solve_nearest(target, reference)) {
      ++solved;
      const core::Transform reached = arm.ik.forward(*solution);
      worst_position = std::max(worst_position, (reached.translation() - target.translation()).norm());
      worst_rotation = std::max(worst_rotation, (reached.linear() - target.linear()).cwiseAbs().maxCoeff());
    }
    for (const SevenJoints& s : arm.ik.solve_at_roll(target, q[2], q)) {
      double distance = 0.0;
      for (std::size_t i = 0; i < 7; ++i) distance = std::max(distance, std::abs(s[i] - q[i]));
      if (distance < 1e-6) {
        ++recovered;
        break;
      }
    }
  }
  std::ostringstream figures;
  figures << solved << " solved, " << recovered << " recovered at their roll, worst " << std::scientific
          << worst_position << " m, " << worst_rotation;
  ::testing::Test::RecordProperty("round_trips", figures.str());
  EXPECT_EQ(solved, samples) << figures.str();
  EXPECT_GE(recovered, samples * 999 / 1000) << figures.str();
  EXPECT_LE(worst_position, 1e-9) << figures.str();
  EXPECT_LE(worst_rotation, 1e-9) << figures.str();
}

TEST(SevenRIk, TestArmSolvesEveryReachablePose) { round_trips(test_arm(), 100'000); }

TEST(SevenRIk, Pr2RightArmSolvesEveryReachablePose) {
  EUGENE_REQUIRE_SHARED();
  round_trips(pr2_right_arm(), 100'000);
}

TEST(SevenRIk, APoseOutOfReachHasNoSolution) {
  const Arm arm = test_arm();
  core::Transform far = core::Transform::Identity();
  far.translation() = core::Vec3(2.0, 0.0, 0.0);
  EXPECT_FALSE(arm.ik.solve_nearest(far, middle(arm.ik)));
}

TEST(SevenRIk, FollowingAPathKeepsTheRollAndTheBranch) {
  const Arm arm = test_arm();
  SevenJoints previous{-0.8, 0.3, -1.2, -1.1, 0.4, -0.9, 0.2};
  double largest_step = 0.0;
  for (int step = 1; step <= 300; ++step) {
    const SevenJoints q{-0.8 + 0.003 * step, 0.3 + 0.001 * step, -1.2,
                        -1.1 + 0.002 * step, 0.4 - 0.004 * step, -0.9 + 0.001 * step,
                        0.2 + 0.01 * step};
    const auto solved = arm.ik.solve_nearest(arm.ik.forward(q), previous);
    ASSERT_TRUE(solved) << "step " << step;
    for (std::size_t i = 0; i < 7; ++i)
      largest_step = std::max(largest_step, std::abs((*solved)[i] - previous[i]));
    previous = *solved;
  }
  EXPECT_LT(largest_step, 0.011);  // the path's own largest joint step is 0.01 rad
}

// A previous configuration far outside the limits (or not finite) is no
// reason to fail: the roll starts from its nearest limit.
TEST(SevenRIk, APreviousConfigurationFarOutsideTheLimitsStillSolves) {
  const Arm arm = test_arm();
  const SevenJoints q{-0.8, 0.3, -1.2, -1.1, 0.4, -0.9, 0.2};
  const core::Transform target = arm.ik.forward(q);
  SevenJoints far = q;
  far[2] = 40.0;
  far[0] = -30.0;
  const auto solved = arm.ik.solve_nearest(target, far);
  ASSERT_TRUE(solved);
  EXPECT_LE((arm.ik.forward(*solved).translation() - target.translation()).norm(), 1e-9);
  core::Transform bad = target;
  bad.translation().z() = std::nan("");
  EXPECT_FALSE(arm.ik.solve_nearest(bad, q));
}

TEST(SevenRIk, AnArmOfAnotherFamilyIsRefusedWithTheReason) {
  kinematics::SevenRArm bent = test_arm().ik.arm();
  bent.axis[3] = Eigen::AngleAxisd(0.2, core::Vec3::UnitX()) * bent.axis[3];
  auto refused = SevenRIk::make(bent);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("joint 4 is not parallel to joint 2"), std::string::npos);
}

}  // namespace
}  // namespace eugene::robots
