// Robot forward kinematics: a hand-computed arm, and PR2, UR5 and JVRC-1
// against orocos KDL (an independent implementation, fed by kdl_parser) on
// 10,000 random configurations each.

#include "robots/forward_kinematics.h"

#include <cmath>
#include <map>
#include <random>
#include <sstream>

#include <gtest/gtest.h>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include "robots/urdf_loader.h"
#include "tests/support/test_paths.h"

namespace eugene::robots {
namespace {

namespace fs = std::filesystem;
using core::Transform;
using core::Vec3;

TEST(ForwardKinematics, HandComputedArm) {
  auto model = load_urdf(testing::test_data("urdf/two_link_arm.urdf"));
  ASSERT_TRUE(model) << model.error().what();
  const double shoulder = 0.7, elbow = -0.4, slide = 0.06;
  const Transform root = Transform(Eigen::Translation3d(1, 2, 0) * Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
  const auto poses = link_poses(*model, Eigen::Vector3d(shoulder, elbow, slide), root);
  const auto pose_of = [&](const char* link) {
    return poses[static_cast<std::size_t>(model->link_index(link))];
  };

  const Transform upper = root * Eigen::Translation3d(0, 0, 0.1) * Eigen::AngleAxisd(shoulder, Vec3::UnitZ());
  const Transform forearm = upper * Eigen::Translation3d(0.5, 0, 0) * Eigen::AngleAxisd(elbow, Vec3::UnitY());
  const Transform hand = forearm * Eigen::Translation3d(0.4 + slide, 0, 0);
  const Transform finger = hand * Eigen::Translation3d(0, 0, 0.05 + 2 * slide + 0.01);
  EXPECT_TRUE(pose_of("base").isApprox(root, 1e-12));
  EXPECT_TRUE(pose_of("upper_arm").isApprox(upper, 1e-12));
  EXPECT_TRUE(pose_of("forearm").isApprox(forearm, 1e-12));
  EXPECT_TRUE(pose_of("hand").isApprox(hand, 1e-12));
  EXPECT_TRUE(pose_of("finger").isApprox(finger, 1e-12));
}

// A configuration drawn within the limits; continuous joints over a full turn
// and more.
Eigen::VectorXd random_configuration(const RobotModel& model, std::mt19937_64& rng) {
  Eigen::VectorXd q(model.dof_count());
  const Eigen::VectorXd lower = model.lower_limits(), upper = model.upper_limits();
  for (int d = 0; d < model.dof_count(); ++d) {
    const bool bounded = std::isfinite(lower[d]) && std::isfinite(upper[d]);
    std::uniform_real_distribution<double> draw(bounded ? lower[d] : -4.0, bounded ? upper[d] : 4.0);
    q[d] = draw(rng);
  }
  return q;
}

struct ReferenceRobot {
  const char* urdf;
  const char* folder;
};

class AgainstKdl : public ::testing::TestWithParam<ReferenceRobot> {};

TEST_P(AgainstKdl, EveryLinkOnTenThousandConfigurations) {
  EUGENE_REQUIRE_SHARED();
  const fs::path robots = testing::shared_dir() / "assets-ref/robots";
  const fs::path urdf = robots / GetParam().urdf;
  auto model = load_urdf(urdf, {.search_path = {robots / GetParam().folder}});
  ASSERT_TRUE(model) << model.error().what();
  KDL::Tree tree;
  ASSERT_TRUE(kdl_parser::treeFromFile(urdf.string(), tree));
  KDL::TreeFkSolverPos_recursive solver(tree);

  // KDL has no mimic joints: each gets the position Eugene derives for it.
  std::map<std::string, int> kdl_index;
  for (const auto& [name, element] : tree.getSegments()) {
    const KDL::Segment& segment = GetTreeElementSegment(element);
    if (segment.getJoint().getType() != KDL::Joint::None)
      kdl_index[segment.getJoint().getName()] = static_cast<int>(GetTreeElementQNr(element));
  }
  ASSERT_EQ(kdl_index.size(), static_cast<std::size_t>(std::count_if(
                                  model->joints.begin(), model->joints.end(),
                                  [](const Joint& joint) { return joint.type != JointType::kFixed; })));

  std::mt19937_64 rng(20261225);
  double worst_position = 0.0, worst_rotation = 0.0;
  KDL::JntArray q_kdl(tree.getNrOfJoints());
  for (int sample = 0; sample < 10'000; ++sample) {
    const Eigen::VectorXd q = random_configuration(*model, rng);
    const Eigen::VectorXd positions = model->joint_positions(q);
    for (std::size_t j = 0; j < model->joints.size(); ++j) {
      if (const auto it = kdl_index.find(model->joints[j].name); it != kdl_index.end())
        q_kdl(static_cast<unsigned>(it->second)) = positions[static_cast<Eigen::Index>(j)];
    }
    const std::vector<Transform> poses = link_poses(*model, q);
    for (std::size_t l = 0; l < model->links.size(); ++l) {
      KDL::Frame frame;
      ASSERT_GE(solver.JntToCart(q_kdl, frame, model->links[l].name), 0) << model->links[l].name;
      const Vec3 kdl_position(frame.p.x(), frame.p.y(), frame.p.z());
      core::Mat3 kdl_rotation;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) kdl_rotation(r, c) = frame.M(r, c);
      worst_position = std::max(worst_position, (poses[l].translation() - kdl_position).norm());
      worst_rotation = std::max(worst_rotation, (poses[l].linear() - kdl_rotation).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LE(worst_position, 1e-9) << "[m]";
  EXPECT_LE(worst_rotation, 1e-9);
  std::ostringstream worst;
  worst << std::scientific << worst_position << " m, " << worst_rotation;
  RecordProperty("worst_position_and_rotation", worst.str());
}

INSTANTIATE_TEST_SUITE_P(Shared, AgainstKdl,
                         ::testing::Values(ReferenceRobot{"pr2/robots/pr2_description/urdf/pr2.urdf", "pr2"},
                                           ReferenceRobot{"ur5/robots/ur_description/urdf/ur5_robot.urdf",
                                                          "ur5"},
                                           ReferenceRobot{"jvrc1/urdf/jvrc1.urdf", "jvrc1"}),
                         [](const auto& test) { return std::string(test.param.folder); });

}  // namespace
}  // namespace eugene::robots
