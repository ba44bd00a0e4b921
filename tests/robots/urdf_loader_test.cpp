// Robots read from URDF: what a hand-written arm holds, the three reference
// robots of ../shared, and the bad-URDF corpus, each refused at its line.

#include "robots/urdf_loader.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/support/test_paths.h"

namespace eugene::robots {
namespace {

namespace fs = std::filesystem;
using testing::shared_dir;
using testing::test_data;

TEST(UrdfLoader, ReadsEveryPartOfAHandWrittenArm) {
  auto model = load_urdf(test_data("urdf/two_link_arm.urdf"));
  ASSERT_TRUE(model) << model.error().what();
  EXPECT_EQ(model->name, "two_link_arm");
  ASSERT_EQ(model->links.size(), 5u);
  ASSERT_EQ(model->joints.size(), 4u);
  EXPECT_EQ(model->links[static_cast<std::size_t>(model->root_link)].name, "base");
  // The mimic finger is no degree of freedom.
  ASSERT_EQ(model->dof_count(), 3);
  EXPECT_EQ(model->joints[static_cast<std::size_t>(model->dof_joints[0])].name, "shoulder");
  EXPECT_EQ(model->joints[static_cast<std::size_t>(model->dof_joints[2])].name, "slide");

  const Joint& shoulder = model->joints[static_cast<std::size_t>(model->joint_index("shoulder"))];
  EXPECT_EQ(shoulder.type, JointType::kRevolute);
  EXPECT_DOUBLE_EQ(shoulder.limits.lower, -3.0);
  EXPECT_DOUBLE_EQ(shoulder.limits.upper, 3.0);
  EXPECT_DOUBLE_EQ(shoulder.limits.velocity, 2.0);
  EXPECT_DOUBLE_EQ(shoulder.limits.effort, 50.0);
  EXPECT_EQ(shoulder.line, 33);
  EXPECT_TRUE(shoulder.axis.isApprox(core::Vec3::UnitZ()));
  EXPECT_TRUE(shoulder.origin.translation().isApprox(core::Vec3(0, 0, 0.1)));

  const Joint& elbow = model->joints[static_cast<std::size_t>(model->joint_index("elbow"))];
  EXPECT_EQ(elbow.type, JointType::kContinuous);
  EXPECT_TRUE(std::isinf(elbow.limits.lower) && elbow.limits.lower < 0);
  EXPECT_TRUE(std::isinf(elbow.limits.upper) && std::isinf(elbow.limits.velocity));

  const Joint& finger = model->joints[static_cast<std::size_t>(model->joint_index("finger_joint"))];
  ASSERT_TRUE(finger.mimic);
  EXPECT_EQ(finger.mimic->joint, model->joint_index("slide"));
  EXPECT_DOUBLE_EQ(finger.mimic->multiplier, 2.0);
  EXPECT_DOUBLE_EQ(finger.mimic->offset, 0.01);
  EXPECT_EQ(finger.dof, -1);
  const Eigen::VectorXd positions = model->joint_positions(Eigen::Vector3d(0.5, -0.2, 0.05));
  EXPECT_DOUBLE_EQ(positions[model->joint_index("finger_joint")], 0.11);

  const Link& base = model->links[static_cast<std::size_t>(model->link_index("base"))];
  ASSERT_TRUE(base.inertial);
  EXPECT_DOUBLE_EQ(base.inertial->mass, 4.0);
  EXPECT_DOUBLE_EQ(base.inertial->inertia(2, 2), 0.2);
  EXPECT_TRUE(base.inertial->frame.translation().isApprox(core::Vec3(0, 0, 0.05)));
  ASSERT_EQ(base.visuals.size(), 1u);
  EXPECT_EQ(base.visuals[0].kind, Geometry::Kind::kCylinder);
  EXPECT_DOUBLE_EQ(base.visuals[0].radius, 0.1);
  ASSERT_TRUE(base.visuals[0].rgba);  // the named top-level material
  EXPECT_DOUBLE_EQ((*base.visuals[0].rgba)[0], 0.5);
  ASSERT_EQ(base.collisions.size(), 1u);
  EXPECT_EQ(base.collisions[0].kind, Geometry::Kind::kBox);
  EXPECT_TRUE(base.collisions[0].size.isApprox(core::Vec3(0.2, 0.2, 0.1)));

  const Link& upper = model->links[static_cast<std::size_t>(model->link_index("upper_arm"))];
  // rpy (0, π/2, 0) turns the cylinder's Z onto the link's X.
  EXPECT_TRUE((upper.visuals[0].origin.linear() * core::Vec3::UnitZ()).isApprox(core::Vec3::UnitX(), 1e-12));

  const Link& forearm = model->links[static_cast<std::size_t>(model->link_index("forearm"))];
  ASSERT_EQ(forearm.collisions.size(), 1u);
  EXPECT_EQ(forearm.collisions[0].kind, Geometry::Kind::kMesh);
  EXPECT_TRUE(fs::equivalent(forearm.collisions[0].mesh, test_data("urdf/meshes/tetra.stl")));
  EXPECT_TRUE(forearm.collisions[0].scale.isApprox(core::Vec3::Constant(0.1)));
}

TEST(UrdfLoader, JointsComeParentFirst) {
  auto model = load_urdf(test_data("urdf/two_link_arm.urdf"));
  ASSERT_TRUE(model);
  for (std::size_t j = 0; j < model->joints.size(); ++j) {
    const int parent_joint =
        model->links[static_cast<std::size_t>(model->joints[j].parent_link)].parent_joint;
    EXPECT_LT(parent_joint, static_cast<int>(j));
  }
}

// What urdfdom accepts Eugene accepts too: "+0.1" is a number.
TEST(UrdfLoader, NumbersMayCarryAPlusSign) {
  auto model = parse_urdf(R"(<robot name="r"><link name="a"/><link name="b"/>
    <joint name="j" type="prismatic"><parent link="a"/><child link="b"/><origin xyz="+0.1 0 0"/>
    <limit lower="0" upper="+0.5" velocity="1" effort="1"/></joint></robot>)",
                          testing::temp_dir("urdf_plus") / "r.urdf");
  ASSERT_TRUE(model) << model.error().what();
  EXPECT_DOUBLE_EQ(model->joints[0].origin.translation().x(), 0.1);
  EXPECT_DOUBLE_EQ(model->joints[0].limits.upper, 0.5);
}

TEST(UrdfLoader, AbsentFileIsMissingInput) {
  auto model = load_urdf(test_data("urdf/no_such_robot.urdf"));
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().code, core::ErrorCode::kMissingInput);
}

struct BadUrdf {
  const char* file;
  int line;
  const char* reason;
};

class BadUrdfCorpus : public ::testing::TestWithParam<BadUrdf> {};

TEST_P(BadUrdfCorpus, IsRefusedAtItsLine) {
  const BadUrdf& bad = GetParam();
  const fs::path path = test_data(std::string("urdf/bad/") + bad.file);
  auto model = load_urdf(path);
  ASSERT_FALSE(model) << bad.file << " was accepted";
  EXPECT_EQ(model.error().code, core::ErrorCode::kBadInput);
  EXPECT_EQ(model.error().file, path.string());
  EXPECT_EQ(model.error().line, bad.line) << model.error().what();
  EXPECT_NE(model.error().message.find(bad.reason), std::string::npos) << model.error().what();
  EXPECT_EQ(model.error().what().find('\n'), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    Files, BadUrdfCorpus,
    ::testing::Values(BadUrdf{"box_two_sizes.urdf", 7, "'size' has 2 numbers, expected 3"},
                      BadUrdf{"cycle_all_links.urdf", 3, "the joints form a cycle"},
                      BadUrdf{"cycle_detached.urdf", 18, "link 'c' is on a cycle of joints"},
                      BadUrdf{"duplicate_link.urdf", 6, "a second link named 'a'"},
                      BadUrdf{"empty.urdf", 1, "not well-formed XML (empty document)"},
                      BadUrdf{"floating_joint.urdf", 6, "type 'floating' is not supported"},
                      BadUrdf{"infinite_limit.urdf", 9, "'upper': 'inf' is not a finite number"},
                      BadUrdf{"limits_reversed.urdf", 9, "lower limit 1.5 is above upper limit -1.5"},
                      BadUrdf{"malformed_xml.urdf", 6, "not well-formed XML (mismatched element)"},
                      BadUrdf{"mesh_missing.urdf", 6, "absent.stl' does not exist"},
                      BadUrdf{"mesh_outside.urdf", 6,
                              "'/etc/hosts' lies outside the URDF file's folder and the search path"},
                      BadUrdf{"mesh_package_escape.urdf", 6, "leaves the search path"},
                      BadUrdf{"mimic_unknown_joint.urdf", 6, "mimics joint 'nobody', which does not exist"},
                      BadUrdf{"missing_parent_link.urdf", 6, "names link 'ghost', which does not exist"},
                      BadUrdf{"nan_origin.urdf", 9, "'xyz': 'nan' is not a finite number"},
                      BadUrdf{"negative_mass.urdf", 6, "negative mass"},
                      BadUrdf{"no_child_element.urdf", 6, "has no <child link=...>"},
                      BadUrdf{"overflowing_number.urdf", 9, "'1e999' is not a finite number"},
                      BadUrdf{"revolute_without_limit.urdf", 6, "revolute joint 'j' has no <limit>"},
                      BadUrdf{"root_not_robot.urdf", 3, "the root element is not <robot>"},
                      BadUrdf{"self_loop.urdf", 5, "joins link 'a' to itself"},
                      BadUrdf{"two_parents.urdf", 12,
                              "link 'c' is the child of both joint 'ac' and joint 'bc'"},
                      BadUrdf{"two_roots.urdf", 6, "links 'a' and 'c' both have no parent joint"},
                      BadUrdf{"unknown_joint_type.urdf", 6, "unknown joint type 'hinge'"},
                      BadUrdf{"zero_axis.urdf", 9, "axis has zero length"},
                      BadUrdf{"name_with_control_character.urdf", 4, "<link> name is not printable UTF-8"},
                      BadUrdf{"limit_without_velocity.urdf", 9, "<limit> attribute 'velocity' is missing"},
                      BadUrdf{"inertial_without_inertia.urdf", 5, "<inertial> has no <inertia>"},
                      BadUrdf{"fixed_joint_mimic.urdf", 14, "fixed joint 'k' cannot mimic a joint"}),
    [](const auto& test) {
      std::string name = test.param.file;
      name = name.substr(0, name.find('.'));
      return name;
    });

struct ReferenceRobot {
  const char* urdf;    // under ../shared/assets-ref/robots
  const char* folder;  // its search path
  std::size_t links;
  int dofs;
};

class ReferenceRobots : public ::testing::TestWithParam<ReferenceRobot> {};

// PR2, UR5 and JVRC-1 as published: every mesh found inside the robot's folder.
TEST_P(ReferenceRobots, LoadWithEveryMeshInsideItsFolder) {
  EUGENE_REQUIRE_SHARED();
  const fs::path robots = shared_dir() / "assets-ref/robots";
  const ReferenceRobot& robot = GetParam();
  auto model = load_urdf(robots / robot.urdf, {.search_path = {robots / robot.folder}});
  ASSERT_TRUE(model) << model.error().what();
  EXPECT_EQ(model->links.size(), robot.links);
  EXPECT_EQ(model->dof_count(), robot.dofs);
  std::size_t meshes = 0;
  const fs::path root = fs::canonical(robots / robot.folder);
  for (const Link& link : model->links) {
    for (const auto* geometries : {&link.visuals, &link.collisions}) {
      for (const Geometry& geometry : *geometries) {
        if (geometry.kind != Geometry::Kind::kMesh) continue;
        ++meshes;
        const fs::path mesh = fs::canonical(geometry.mesh);
        EXPECT_TRUE(mesh.string().starts_with(root.string())) << mesh;
      }
    }
  }
  EXPECT_GT(meshes, 0u);
  for (int d = 0; d < model->dof_count(); ++d) {
    const Joint& joint = model->joints[static_cast<std::size_t>(model->dof_joints[d])];
    EXPECT_LE(joint.limits.lower, joint.limits.upper) << joint.name;
    EXPECT_GT(joint.limits.velocity, 0.0) << joint.name;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Shared, ReferenceRobots,
    ::testing::Values(ReferenceRobot{"pr2/robots/pr2_description/urdf/pr2.urdf", "pr2", 82, 20},
                      ReferenceRobot{"ur5/robots/ur_description/urdf/ur5_robot.urdf", "ur5", 11, 6},
                      ReferenceRobot{"jvrc1/urdf/jvrc1.urdf", "jvrc1", 60, 34}),
    [](const auto& test) { return std::string(test.param.folder); });

TEST(UrdfLoader, MeshesOfAPackageNeedTheirFolderOnTheSearchPath) {
  EUGENE_REQUIRE_SHARED();
  const fs::path urdf = shared_dir() / "assets-ref/robots/pr2/robots/pr2_description/urdf/pr2.urdf";
  auto model = load_urdf(urdf);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().code, core::ErrorCode::kBadInput);
  EXPECT_EQ(model.error().line, 74);
  EXPECT_NE(model.error().message.find("not found in the search path"), std::string::npos);
}

}  // namespace
}  // namespace eugene::robots
