// A robot's joint trajectory file: what it holds, its velocities and the
// largest velocity against the URDF's limits.

#include "exporters/joint_trajectory.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "robots/urdf_loader.h"
#include "tests/support/run_eugene.h"
#include "tests/support/test_paths.h"

namespace eugene::exporters {
namespace {

robots::RobotModel arm() {
  auto model = robots::load_urdf(testing::test_data("urdf/two_link_arm.urdf"));
  EXPECT_TRUE(model) << model.error().what();
  return *model;
}

TEST(JointTrajectory, VelocitiesAreCentralDifferencesAndOneSidedAtTheEnds) {
  const std::vector<Eigen::VectorXd> q{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.1, 0, 0.01),
                                       Eigen::Vector3d(0.3, -0.2, 0.02)};
  const auto v = joint_velocities(q, 10.0);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_TRUE(v[0].isApprox(Eigen::Vector3d(1.0, 0.0, 0.1)));
  EXPECT_TRUE(v[1].isApprox(Eigen::Vector3d(1.5, -1.0, 0.1)));
  EXPECT_TRUE(v[2].isApprox(Eigen::Vector3d(2.0, -2.0, 0.1)));
  EXPECT_TRUE(joint_velocities({q[0]}, 10.0)[0].isZero());
}

TEST(JointTrajectory, TheLargestRatioSkipsUnlimitedJoints) {
  const robots::RobotModel model = arm();
  // shoulder 2 rad/s, elbow continuous without a velocity limit, slide 0.5 m/s.
  const std::vector<Eigen::VectorXd> v{Eigen::Vector3d(1.0, 50.0, 0.1), Eigen::Vector3d(-1.5, 0, 0.45)};
  const VelocityRatio largest = largest_velocity_ratio(model, v);
  EXPECT_EQ(largest.dof, 2);
  EXPECT_EQ(largest.frame, 1);
  EXPECT_DOUBLE_EQ(largest.ratio, 0.9);
}

TEST(JointTrajectory, TheFileHoldsNamesTimesPositionsAndVelocities) {
  const robots::RobotModel model = arm();
  std::vector<Eigen::VectorXd> q;
  for (int f = 0; f < 31; ++f) q.push_back(Eigen::Vector3d(0.05 * f, -0.02 * f, 0.001 * f));
  const auto out = testing::temp_dir("joint_trajectory") / "arm.json";
  ASSERT_TRUE(write_joint_trajectory(model, q, 30.0, out));
  const auto file = nlohmann::json::parse(testing::slurp(out));
  EXPECT_EQ(file["format"], "eugene-joint-trajectory");
  EXPECT_EQ(file["joints"], nlohmann::json({"shoulder", "elbow", "slide"}));
  EXPECT_TRUE(file["velocity_limits"][1].is_null());
  ASSERT_EQ(file["points"].size(), 31u);
  EXPECT_DOUBLE_EQ(file["points"][30]["time"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(file["points"][30]["positions"][0].get<double>(), 1.5);
  EXPECT_NEAR(file["points"][10]["velocities"][0].get<double>(), 1.5, 1e-12);
  EXPECT_EQ(file["largest_velocity_ratio"]["joint"], "shoulder");
  EXPECT_NEAR(file["largest_velocity_ratio"]["ratio"].get<double>(), 0.75, 1e-12);
}

TEST(JointTrajectory, ConfigurationsOfAnotherRobotWriteNothing) {
  const auto out = testing::temp_dir("joint_trajectory_bad") / "arm.json";
  const auto written = write_joint_trajectory(arm(), {Eigen::VectorXd::Zero(6)}, 30.0, out);
  ASSERT_FALSE(written);
  EXPECT_EQ(written.error().code, core::ErrorCode::kInternal);
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace eugene::exporters
