#include "pipeline/run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "kinematics/arm_skeleton.h"
#include "kinematics/grasp.h"
#include "locomotion/quality.h"
#include "mocap/bvh.h"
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
  return {std::move(*scene), std::move(*cast)};
}

// The whole run on the scene as it is now (a test may have changed it).
core::Result<RunResult> run_loaded(const Loaded& loaded) {
  auto model = reduced_model(loaded.scene, loaded.cast);
  if (!model) return std::unexpected(model.error());
  planning::PlannerSettings settings = planner_settings(loaded.scene, loaded.cast);
  settings.learn_until_connected = true;
  core::StageContext context;
  return run(loaded.scene, loaded.cast, *model, settings, context);
}

// The largest frame-to-frame local rotation change over all joints of the
// library's own clips: the "no pops" reference of the locomotion issue.
double largest_source_step(const std::filesystem::path& library) {
  double largest = 0.0;
  for (const auto& entry : std::filesystem::directory_iterator(library)) {
    if (entry.path().extension() != ".bvh") continue;
    auto bvh = mocap::read_bvh(entry.path());
    if (bvh) largest = std::max(largest, locomotion::continuity(bvh->clip).max_joint_step_rad);
  }
  return largest;
}

struct Case {
  const char* scene;
  const char* tuning;  // a method the scene must exercise (thesis 4.4), empty for none
};

class BuiltinScene : public ::testing::TestWithParam<Case> {};

// Each built-in scene ends with zero residual collisions by an independent
// dense pass (the environment and the arms against the body), every hand on
// its grasp frame in position and orientation,
// no pops beyond the walk's own, and the tuning path it was built to show.
TEST_P(BuiltinScene, EndsCollisionFreeWithHandsOnTheObject) {
  const Case c = GetParam();
  Loaded loaded = load_builtin(c.scene);
  // Learning stops when start and goal connect, which is deterministic; the
  // scene's wall-clock budget would make a loaded test machine fail instead.
  loaded.scene.planning.time_budget = 600;
  auto result = run_loaded(loaded);
  ASSERT_TRUE(result) << result.error().what();
  ASSERT_TRUE(result->ok) << result->failed_stage << ": " << result->reason;
  const Animation& animation = result->animation;
  ASSERT_EQ(animation.frame_count(), static_cast<int>(result->timed.frames.size()));

  auto checker = ResidualChecker::make(loaded.cast, *reduced_model(loaded.scene, loaded.cast));
  ASSERT_TRUE(checker);
  EXPECT_EQ(count_colliding_frames(animation, *checker), 0);

  const double source_step = largest_source_step(loaded.scene.actors[0].motion_library);
  for (std::size_t a = 0; a < animation.actors.size(); ++a) {
    const ActorAnimation& actor = animation.actors[a];
    const Actor& member = loaded.cast.actor(static_cast<int>(a));
    for (const HandTrack& hand : actor.hands) {
      if (!hand.holds) continue;
      const kinematics::SkeletonArm& arm = *member.arm(hand.grasp.hand);
      for (int f = 0; f < animation.frame_count(); ++f) {
        const core::Transform palm = kinematics::hand_frame(arm, actor.clip.skeleton, actor.clip.frames[f]);
        const core::Transform want = palm_world(animation.object[f], hand.grasp);
        ASSERT_LE((palm.translation() - want.translation()).norm(), 1e-3)
            << "actor " << a << " frame " << f << " recorded " << hand.error[f] << " beyond limits "
            << static_cast<int>(hand.beyond_limits[f]) << " hand "
            << (hand.grasp.hand == scenes::Hand::kLeft ? "left" : "right");
        const core::Mat3 got = palm.linear() * kinematics::grasp_to_hand(arm);
        ASSERT_LE(core::rotation_angle_between(core::Quat(got), core::Quat(want.linear())), 1e-6)
            << "actor " << a << " frame " << f;
      }
    }
    // No arm through the body (the body model's capsules, DESIGN §5 self-penetration).
    const SelfContact self = self_contact(member.body(), actor.clip);
    EXPECT_EQ(self.frames_over, 0) << "actor " << a << ": " << self.worst_pair << " by "
                                   << 1000.0 * self.max_overlap_m << " mm at frame " << self.worst_frame;
    const locomotion::Continuity jumps = locomotion::continuity(actor.clip);
    const locomotion::Continuity walking = locomotion::continuity(actor.locomotion->clip);
    std::printf(
        "%s %s: %d frames, largest joint step %.3f rad (%s, frame %d); walk alone %.3f; source %.3f\n",
        c.scene, loaded.scene.actors[a].name.c_str(), animation.frame_count(), jumps.max_joint_step_rad,
        actor.clip.skeleton.joints[jumps.worst_joint].name.c_str(), jumps.worst_frame,
        walking.max_joint_step_rad, source_step);
    // Arms on the object and tuning move no faster than the walk itself.
    EXPECT_LE(jumps.max_joint_step_rad, std::max(0.25, 1.5 * walking.max_joint_step_rad));
    EXPECT_LE(jumps.max_joint_step_rad, 3.0 * source_step);
  }
  for (const TuningAction& t : result->tuning.actions) {
    std::printf("  tuning: %s %s frames %d-%d (%s): %s %.3f\n", loaded.scene.actors[t.actor].name.c_str(),
                to_string(t.chain), t.first, t.last, t.obstacle.c_str(), t.method.c_str(), t.amount);
  }
  if (*c.tuning) {
    const auto& actions = result->tuning.actions;
    EXPECT_TRUE(
        std::any_of(actions.begin(), actions.end(), [&](const auto& t) { return t.method == c.tuning; }))
        << c.scene << " should exercise " << c.tuning;
  }
}

INSTANTIATE_TEST_SUITE_P(Thesis, BuiltinScene,
                         ::testing::Values(Case{"mariachi", "swivel"}, Case{"pizza", "object re-sampling"},
                                           Case{"columns", "spine-head bend"},
                                           Case{"factory", "random + warp"}),
                         [](const auto& param_info) { return std::string(param_info.param.scene); });

// A palm target too close to the shoulder is met as near as the arm goes
// along the line from the shoulder: for every such target on one ray the
// palm lands on the same point (the elbow at its flexion limit), beyond the
// target — never a pose left over from a failed search.
TEST(Manipulation, TargetsTooCloseToTheShoulderAllLandOnTheNearestReachablePoint) {
  const Loaded loaded = load_builtin("mariachi");
  const kinematics::SkeletonArm& arm = *loaded.cast.actor(0).arm(scenes::Hand::kRight);
  const auto library = locomotion::MotionLibrary::load(loaded.scene.actors[0].motion_library);
  ASSERT_TRUE(library) << library.error().what();
  const mocap::Skeleton& skeleton = library->skeleton();
  const mocap::Pose rest = mocap::rest_pose(skeleton);
  const core::Transform chain = kinematics::chain_frame(arm, skeleton, rest);
  const core::Vec3 direction = core::Vec3(1.0, -0.3, -0.6).normalized();  // [chain frame] ahead, out, down
  std::optional<core::Vec3> landed;
  int too_close = 0;
  for (double d = 0.02; d < 0.6; d += 0.005) {
    core::Transform palm = chain;
    palm.translation() = chain * (arm.chain.shoulder + d * direction);
    mocap::Pose pose = rest;
    const kinematics::GraspResult result = kinematics::solve_grasp(arm, skeleton, palm, 0.0, pose);
    if (result.status != kinematics::ArmIkStatus::kTooClose) continue;
    ++too_close;
    const core::Vec3 reached = kinematics::hand_frame(arm, skeleton, pose).translation();
    if (!landed) landed = reached;
    EXPECT_LT((reached - *landed).norm(), 1e-3) << "target " << d << " m from the shoulder";
    EXPECT_GE((reached - palm.translation()).dot(chain.linear() * direction), -1e-6) << d;
  }
  EXPECT_GT(too_close, 10);
}

TEST(Run, AnImpossibleTaskSaysWhichStageFailed) {
  Loaded loaded = load_builtin("mariachi");
  // The goal walled in: a box around it, apart from the goal itself.
  const auto& goal = loaded.scene.actors[0].goal;
  for (int side = 0; side < 4; ++side) {
    scenes::Body wall;
    wall.name = "seal_" + std::to_string(side);
    const bool along_x = side < 2;
    wall.shape = scenes::Box{along_x ? core::Vec3(0.6, 0.02, 1.3) : core::Vec3(0.02, 0.6, 1.3)};
    wall.pose.translation() = core::Vec3(goal.x + (along_x ? 0.0 : (side == 2 ? 0.6 : -0.6)),
                                         goal.y + (along_x ? (side == 0 ? 0.6 : -0.6) : 0.0), 1.3);
    loaded.scene.environment.push_back(wall);
  }
  loaded.scene.object.goal.translation() = core::Vec3(goal.x, goal.y - 0.35, 1.0);
  loaded.scene.planning.time_budget = 1.0;
  auto result = run_loaded(loaded);
  ASSERT_TRUE(result) << result.error().what();
  EXPECT_FALSE(result->ok);
  EXPECT_EQ(result->failed_stage, "plan");
  EXPECT_NE(result->reason.find("no path"), std::string::npos) << result->reason;
}

}  // namespace
}  // namespace eugene::pipeline
