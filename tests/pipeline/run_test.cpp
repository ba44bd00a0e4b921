#include "pipeline/run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "mocap/bvh.h"
#include "mocap/quality.h"
#include "pipeline/manipulation.h"
#include "scenes/scene_loader.h"
#include "tests/support/test_paths.h"

namespace eugene::pipeline {
namespace {

struct Loaded {
  scenes::Scene scene;
  Cast cast;
};

Loaded load_builtin(const std::string& name) {
  auto scene = scenes::load_scene(testing::source_dir() / "assets" / "scenes" / (name + ".yaml"));
  EXPECT_TRUE(scene) << scene.error().what();
  auto cast = load_cast(*scene);
  EXPECT_TRUE(cast) << cast.error().what();
  return {*scene, *cast};
}

// The largest frame-to-frame local rotation change over all joints of the
// library's own clips: the "no pops" reference of the locomotion issue.
double largest_source_step(const std::filesystem::path& library) {
  double largest = 0.0;
  for (const auto& entry : std::filesystem::directory_iterator(library)) {
    if (entry.path().extension() != ".bvh") continue;
    auto bvh = mocap::read_bvh(entry.path());
    if (bvh) largest = std::max(largest, mocap::continuity(bvh->clip).max_joint_step_rad);
  }
  return largest;
}

TEST(Run, MariachiEndsCollisionFreeWithHandsOnTheTray) {
  Loaded loaded = load_builtin("mariachi");
  PlannerSettings settings = planner_settings(loaded.scene, loaded.cast);
  settings.learn_until_connected = true;
  auto result = run(loaded.scene, loaded.cast, settings);
  ASSERT_TRUE(result) << result.error().what();
  ASSERT_TRUE(result->ok) << result->failed_stage << ": " << result->reason;
  const Animation& animation = result->animation;
  ASSERT_EQ(animation.frame_count(), static_cast<int>(result->timed.frames.size()));

  // Independent dense pass: a fresh checker, every frame, every part.
  auto checker = ResidualChecker::make(loaded.scene, loaded.cast);
  ASSERT_TRUE(checker);
  EXPECT_EQ(count_colliding_frames(animation, *checker), 0);

  const ActorAnimation& actor = animation.actors[0];
  const CastMember& member = loaded.cast.actors[0];
  for (const HandTrack& hand : actor.hands) {
    ASSERT_TRUE(hand.holds);
    const retarget::SkeletonArm& arm = member.arm(hand.grasp.hand);
    for (int f = 0; f < animation.frame_count(); ++f) {
      const core::Transform palm = retarget::hand_frame(arm, actor.clip.skeleton, actor.clip.frames[f]);
      const core::Transform want = palm_world(animation.object[f], hand.grasp);
      ASSERT_LE((palm.translation() - want.translation()).norm(), 1e-3) << "frame " << f;
      // The palm's orientation matches the grasp frame too (fingers and palm normal).
      const core::Mat3 got = palm.linear() * grasp_to_hand(arm);
      EXPECT_LE(core::rotation_angle_between(core::Quat(got), core::Quat(want.linear())), 1e-6)
          << "frame " << f;
    }
  }
  const mocap::Continuity jumps = mocap::continuity(actor.clip);
  const mocap::Continuity walking = mocap::continuity(actor.locomotion.clip);
  std::printf("largest joint step %.3f rad (%s, frame %d); locomotion alone %.3f (%s, %d)\n",
              jumps.max_joint_step_rad, actor.clip.skeleton.joints[jumps.worst_joint].name.c_str(),
              jumps.worst_frame, walking.max_joint_step_rad,
              actor.clip.skeleton.joints[walking.worst_joint].name.c_str(), walking.worst_frame);
  // The arms on the tray move no faster than the walk itself.
  EXPECT_LE(jumps.max_joint_step_rad, std::max(0.2, 1.5 * walking.max_joint_step_rad));
  EXPECT_LE(jumps.max_joint_step_rad, 3.0 * largest_source_step(loaded.scene.actors[0].motion_library))
      << "joint " << actor.clip.skeleton.joints[jumps.worst_joint].name << " frame " << jumps.worst_frame;
}

}  // namespace
}  // namespace eugene::pipeline
