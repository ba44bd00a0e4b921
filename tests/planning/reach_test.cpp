#include "planning/reach.h"

#include <gtest/gtest.h>

#include "core/rng.h"
#include "planning/reduced_model.h"
#include "planning/sampler.h"
#include "tests/planning/planning_scenes.h"

namespace eugene::planning {
namespace {

using core::Vec3;

// A Z-up skeleton in metres, arms hanging down, scaled by `s`: shoulders at
// 1.42 s, ±0.19 s, upper arm 0.30 s, forearm 0.245 s (palm reach 0.60 s).
mocap::Skeleton human(double s) {
  mocap::Skeleton skeleton;
  auto add = [&](const std::string& name, int parent, Vec3 offset) {
    skeleton.joints.push_back(mocap::Joint{name, parent, offset * s, {}, std::nullopt});
    return skeleton.size() - 1;
  };
  const int hips = add("Hips", -1, Vec3(0, 0, 0.95));
  const int spine = add("Spine", hips, Vec3(0, 0, 0.25));
  const int chest = add("Chest", spine, Vec3(0, 0, 0.22));
  const int neck = add("Neck", chest, Vec3(0, 0, 0.08));
  add("Head", neck, Vec3(0, 0, 0.12));
  for (const auto& [side, y] : {std::pair{std::string("Left"), 1.0}, std::pair{std::string("Right"), -1.0}}) {
    const int shoulder = add(side + "Arm", chest, Vec3(0, 0.19 * y, 0.0));
    const int elbow = add(side + "ForeArm", shoulder, Vec3(0, 0, -0.30));
    add(side + "Hand", elbow, Vec3(0, 0, -0.245));
    const int hip = add(side + "UpLeg", hips, Vec3(0, 0.1 * y, 0));
    const int knee = add(side + "Leg", hip, Vec3(0, 0, -0.45));
    const int ankle = add(side + "Foot", knee, Vec3(0, 0, -0.42));
    add(side + "ToeBase", ankle, Vec3(0.12, 0, -0.08));
  }
  return skeleton;
}

mocap::JointRoles roles_of(const mocap::Skeleton& skeleton) {
  mocap::JointRoles roles;
  roles.pelvis = skeleton.find("Hips");
  for (auto [arm, side] : {std::pair{&roles.left_arm, "Left"}, std::pair{&roles.right_arm, "Right"}}) {
    arm->shoulder = skeleton.find(std::string(side) + "Arm");
    arm->elbow = skeleton.find(std::string(side) + "ForeArm");
    arm->wrist = skeleton.find(std::string(side) + "Hand");
  }
  for (auto [leg, side] : {std::pair{&roles.left_leg, "Left"}, std::pair{&roles.right_leg, "Right"}}) {
    leg->hip = skeleton.find(std::string(side) + "UpLeg");
    leg->knee = skeleton.find(std::string(side) + "Leg");
    leg->ankle = skeleton.find(std::string(side) + "Foot");
    leg->toe = skeleton.find(std::string(side) + "ToeBase");
  }
  return roles;
}

TEST(Reach, DefaultHumanHasDocumentedShells) {
  const ReachModel model = ReachModel::human_default();
  EXPECT_EQ(model.validate(), "");
  EXPECT_DOUBLE_EQ(model.left.shoulder.z(), 1.42);
  EXPECT_DOUBLE_EQ(model.left.shoulder.y(), 0.19);
  EXPECT_DOUBLE_EQ(model.right.shoulder.y(), -0.19);
  EXPECT_DOUBLE_EQ(model.left.r_max, 0.60);
  EXPECT_NEAR(model.left.r_min, 0.25, 0.01);
  // A tray held at 1 m, 0.3 m in front: inside; at arm's length plus: outside.
  EXPECT_TRUE(model.left.contains(Vec3(0.3, 0.15, 1.0)));
  EXPECT_FALSE(model.left.contains(Vec3(0.8, 0.15, 1.0)));
  EXPECT_FALSE(model.left.contains(Vec3(-0.2, 0.3, 1.2)));                    // behind the body
  EXPECT_FALSE(model.left.contains(Vec3(0.1, 0.19, 1.3)));                    // too close to the shoulder
  EXPECT_NEAR(model.left.margin(Vec3(0.0, 0.19, 1.42 - 0.5)), -0.102, 1e-9);  // min_forward binds
}

TEST(Reach, FromSkeletonMatchesTheDefaultAndScalesWithSize) {
  const auto skeleton = human(1.0);
  auto model = ReachModel::from_skeleton(skeleton, roles_of(skeleton));
  ASSERT_TRUE(model) << model.error().what();
  const ReachModel expected = ReachModel::human_default();
  // Shoulder height is measured above the lowest foot joint (the toe, on the floor).
  EXPECT_NEAR(model->left.shoulder.z(), expected.left.shoulder.z(), 1e-9);
  EXPECT_NEAR(model->left.shoulder.y(), 0.19, 1e-9);
  EXPECT_NEAR(model->left.r_max, expected.left.r_max, 1e-3);
  EXPECT_NEAR(model->right.r_min, expected.right.r_min, 1e-3);

  const auto tall = human(1.2);
  auto scaled = ReachModel::from_skeleton(tall, roles_of(tall));
  ASSERT_TRUE(scaled);
  EXPECT_NEAR(scaled->left.r_max, 1.2 * model->left.r_max, 1e-9);
  EXPECT_NEAR(scaled->left.shoulder.z(), 1.2 * model->left.shoulder.z(), 1e-9);
  EXPECT_NEAR(scaled->left.z_min, 1.2 * model->left.z_min, 1e-9);
}

TEST(Reach, IncompleteRolesAreRefused) {
  const auto skeleton = human(1.0);
  auto roles = roles_of(skeleton);
  roles.right_arm.elbow = -1;
  auto model = ReachModel::from_skeleton(skeleton, roles);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().code, core::ErrorCode::kBadInput);
}

TEST(Reach, SamplesAreLinkedByConstruction) {
  const auto scene = testing::load_test_scene(testing::two_porters_yaml(4), "reach_sampler");
  auto made = ReducedModel::make(scene, std::vector<ReachModel>(2, ReachModel::human_default()));
  ASSERT_TRUE(made) << made.error().what();
  const auto& model = *made;
  ModelData data = std::move(*ModelData::make(*model));
  EXPECT_FALSE(model->link_break(model->start()));
  EXPECT_FALSE(model->link_break(model->goal()));
  core::Rng rng = core::Rng::stream(4, "reach-test");
  int drawn = 0;
  for (int i = 0; i < 200; ++i) {
    auto q = sample_linked(data, SamplerSettings{}, rng);
    if (!q) continue;
    ++drawn;
    EXPECT_FALSE(model->link_break(*q));
    // Hands in front of both porters, plate within 0.5 rad of level.
    const Vec3 up = q->object_rotation * Vec3::UnitZ();
    EXPECT_GE(up.z(), std::cos(0.5) - 1e-9);
  }
  EXPECT_GE(drawn, 190);  // the link is built, not rejected into
}

// Carriers keep the object near their rest hold, the one they have at the
// start: turned, shifted or let down too far relative to them, the link
// breaks and says which.
TEST(Reach, TheHoldStaysNearHowTheCarriersHoldTheObjectAtTheStart) {
  const auto scene = testing::load_test_scene(testing::two_porters_yaml(4), "reach_hold");
  // Narrow limits, so that the plate turned or moved beyond them is still
  // within both porters' reach shells: the hold is what breaks.
  ModelSettings narrow;
  narrow.max_hold_turn = 0.05, narrow.max_hold_shift = 0.02, narrow.max_hold_drop = 0.02;
  auto made = ReducedModel::make(scene, std::vector<ReachModel>(2, ReachModel::human_default()), narrow);
  ASSERT_TRUE(made) << made.error().what();
  const auto& model = *made;
  const ModelSettings& limits = model->settings();
  Configuration q = model->start();
  ASSERT_FALSE(model->link_break(q));

  Configuration turned = q;
  turned.object_rotation =
      (core::Quat(Eigen::AngleAxisd(limits.max_hold_turn + 0.02, Vec3::UnitZ())) * q.object_rotation)
          .normalized();
  const auto turn = model->link_break(turned);
  ASSERT_TRUE(turn);
  EXPECT_NEAR(turn->turn, 0.02, 1e-9);
  EXPECT_NE(turn->describe(scene).find("turned"), std::string::npos) << turn->describe(scene);

  Configuration shifted = q;
  shifted.object_position.x() += limits.max_hold_shift + 0.01;  // along both porters
  const auto shift = model->link_break(shifted);
  ASSERT_TRUE(shift);
  EXPECT_GT(shift->shift, 0.0);

  Configuration dropped = q;
  dropped.object_position.z() -= limits.max_hold_drop + 0.01;
  const auto drop = model->link_break(dropped);
  ASSERT_TRUE(drop);
  EXPECT_NEAR(drop->drop, 0.01, 1e-9);
  EXPECT_NE(drop->describe(scene).find("lower"), std::string::npos) << drop->describe(scene);

  // Within the band nothing breaks: a little turned, shifted and lowered.
  Configuration near = q;
  near.object_rotation =
      (core::Quat(Eigen::AngleAxisd(0.5 * limits.max_hold_turn, Vec3::UnitZ())) * q.object_rotation)
          .normalized();
  near.object_position.z() -= 0.5 * limits.max_hold_drop;
  EXPECT_FALSE(model->link_break(near)) << model->link_break(near)->describe(scene);
}

}  // namespace
}  // namespace eugene::planning
