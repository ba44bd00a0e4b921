#include "pipeline/body_model.h"

#include <gtest/gtest.h>

#include <memory>

#include "locomotion/locomotion.h"
#include "locomotion/motion_library.h"
#include "pipeline/human.h"
#include "tests/support/test_paths.h"

namespace eugene::pipeline {
namespace {

struct Standing {
  std::shared_ptr<const locomotion::MotionLibrary> library;
  std::unique_ptr<HumanActor> actor;
  mocap::Clip clip;  // one frame: the controller's standing pose
};

Standing stand() {
  auto library = locomotion::MotionLibrary::load(testing::source_dir() / "assets" / "motion");
  EXPECT_TRUE(library) << library.error().what();
  Standing s{std::make_shared<const locomotion::MotionLibrary>(std::move(*library)), nullptr, {}};
  auto actor = HumanActor::make(s.library, 30.0);
  EXPECT_TRUE(actor) << actor.error().what();
  s.actor = std::move(*actor);
  locomotion::Trajectory still;
  still.fps = 30.0;
  still.samples.resize(1);
  auto walked = locomotion::animate_locomotion(still, *s.library);
  EXPECT_TRUE(walked) << walked.error().what();
  s.clip = walked->clip;
  return s;
}

// The right upper arm swung to point at the body's left, straight through
// the chest: what an IK with a tucked elbow does when the object turns.
mocap::Pose arm_through_chest(const Standing& s) {
  mocap::Pose pose = s.clip.frames.front();
  const int shoulder = s.library->roles().right_arm.shoulder;
  const std::vector<core::Transform> world = mocap::forward_kinematics(s.clip.skeleton, pose);
  const core::Quat parent(world[s.clip.skeleton.joints[shoulder].parent].linear());
  const core::Quat to_left(Eigen::AngleAxisd(core::kPi / 2, core::Vec3::UnitX()));  // down → +Y
  pose.rotations[shoulder] = (parent.inverse() * to_left * parent * pose.rotations[shoulder]).normalized();
  return pose;
}

TEST(BodyModel, StandingTouchesNothingAndAnArmThroughTheChestIsSeen) {
  const Standing s = stand();
  const BodyModel& body = s.actor->body();
  ASSERT_FALSE(body.self_pairs().empty());
  const auto standing =
      body.deepest_self_overlap(mocap::forward_kinematics(s.clip.skeleton, s.clip.frames[0]));
  EXPECT_EQ(standing.second, -1) << "standing overlaps by " << standing.first << " m";

  const auto crossed =
      body.deepest_self_overlap(mocap::forward_kinematics(s.clip.skeleton, arm_through_chest(s)));
  ASSERT_GE(crossed.second, 0);
  EXPECT_GT(crossed.first, 0.05);
  const SelfPair& pair = body.self_pairs()[crossed.second];
  EXPECT_EQ(body.parts()[pair.arm_part].chain, BodyChain::kRightArm);
  EXPECT_EQ(body.parts()[pair.other_part].chain, BodyChain::kSpineHead);
  // The left arm, which did not move, sees only the right arm reaching it.
  const std::vector<core::Transform> world = mocap::forward_kinematics(s.clip.skeleton, arm_through_chest(s));
  const auto left = body.deepest_self_overlap(world, BodyChain::kLeftArm);
  if (left.second >= 0) {
    EXPECT_EQ(body.parts()[body.self_pairs()[left.second].other_part].chain, BodyChain::kRightArm);
  }
  EXPECT_GT(body.deepest_self_overlap(world, BodyChain::kRightArm).first, 0.05);
}

TEST(BodyModel, TheSelfPenetrationFigureCountsTheFramesAndNamesTheWorst) {
  const Standing s = stand();
  mocap::Clip clip = s.clip;
  clip.frames = {s.clip.frames[0], arm_through_chest(s), s.clip.frames[0]};
  const SelfContact figure = self_contact(s.actor->body(), clip);
  EXPECT_EQ(figure.frames_over, 1);
  EXPECT_EQ(figure.worst_frame, 1);
  EXPECT_GT(figure.max_overlap_m, 0.05);
  EXPECT_NE(figure.worst_pair.find(" in "), std::string::npos) << figure.worst_pair;
}

}  // namespace
}  // namespace eugene::pipeline
