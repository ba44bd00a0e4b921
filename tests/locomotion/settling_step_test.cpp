#include "locomotion/settling_step.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "locomotion/locomotion.h"
#include "locomotion/naturalness.h"
#include "locomotion/path_spec.h"
#include "tests/support/test_paths.h"

namespace eugene::locomotion {
namespace {

// A walk at 1.2 m/s that stops after `straight` metres and stands 1 s.
Trajectory stop_after(double straight) {
  const std::string spec = "accel 0.8\nspeed 1.2\nstraight " + std::to_string(straight) + "\nhold 1\n";
  auto trajectory = parse_path_spec(spec, "stop.path", 30.0);
  EXPECT_TRUE(trajectory) << trajectory.error().what();
  return *trajectory;
}

// Every stop, whatever the straight before it and so wherever the phase
// froze: once at rest and the settling steps done, the walker stands on
// flat feet side by side, and a foot that moved was lifted clear, not slid.
// Before settling steps, stops after 4, 6 and 10 m ended on tiptoe with a
// foot up to 14 cm behind the other.
void expect_stops_end_standing(const MotionLibrary& library, const char* name) {
  const mocap::JointRoles& roles = library.roles();
  int stepped = 0;
  for (double straight = 3.0; straight <= 12.0; straight += 0.5) {
    SCOPED_TRACE(std::string(name) + ", straight " + std::to_string(straight) + " m");
    const Trajectory trajectory = stop_after(straight);
    auto result = animate_locomotion(trajectory, library);
    ASSERT_TRUE(result) << result.error().what();
    const mocap::Clip& clip = result->clip;
    const std::vector<double> planted = planted_foot_heights(clip, roles);
    const int last = clip.frame_count() - 1;
    // The walk's own last step may land as the body comes to rest, toe
    // first: its heel is given 0.1 s to come down.
    int settled = last;
    while (settled > 0 && trajectory.samples[settled - 1].v == 0.0) --settled;
    settled += 3;
    EXPECT_LE(result->settling_steps.size(), 2u);
    for (const SettlingStep& step : result->settling_steps) {
      settled = std::max(settled, step.last + 1);
      const int ankle = step.foot == 0 ? roles.left_leg.ankle : roles.right_leg.ankle;
      const std::vector<unsigned char>& support =
          step.foot == 0 ? result->right_contact : result->left_contact;
      double highest = 0.0, travel = 0.0, fastest = 0.0;
      int unsupported = 0;
      for (int f = step.first; f <= step.last + 1; ++f) {
        const auto before = mocap::forward_kinematics(clip.skeleton, clip.frames[f - 1]);
        const auto now = mocap::forward_kinematics(clip.skeleton, clip.frames[f]);
        highest = std::max(highest, now[ankle].translation().z() - planted[ankle]);
        const double moved = (now[ankle].translation() - before[ankle].translation()).norm();
        travel += moved;
        fastest = std::max(fastest, moved);
        unsupported += f <= step.last && !support[f];
      }
      EXPECT_GT(highest, 0.01) << "a settling step slides its foot";
      // A swing eased in and out (1.5 x its mean speed at the fastest), not
      // one that jumps as it leaves or meets the floor; the other foot
      // stays pinned, carrying the body.
      EXPECT_LE(fastest, 1.6 * travel / (step.last - step.first + 2))
          << "frames " << step.first << ".." << step.last;
      EXPECT_EQ(unsupported, 0) << "both feet in the air during a settling step";
    }
    stepped += static_cast<int>(result->settling_steps.size());
    ASSERT_LT(settled, last - 1);
    const std::array<int, 4> foot_joints{roles.left_leg.ankle, roles.left_leg.toe, roles.right_leg.ankle,
                                         roles.right_leg.toe};
    for (int f = settled; f <= last; ++f) {
      const auto world = mocap::forward_kinematics(clip.skeleton, clip.frames[f]);
      for (int joint : foot_joints) {
        if (joint < 0) continue;
        EXPECT_LE(world[joint].translation().z() - planted[joint], 0.01)
            << clip.skeleton.joints[joint].name << " up at frame " << f;
      }
      // Side by side in the frame of the final heading.
      const double heading = trajectory.samples[f].heading;
      const core::Vec2 forward(std::cos(heading), std::sin(heading));
      const core::Vec2 apart =
          (world[roles.left_leg.ankle].translation() - world[roles.right_leg.ankle].translation()).head<2>();
      EXPECT_LE(std::abs(apart.dot(forward)), 0.06) << "one foot ahead of the other at frame " << f;
      EXPECT_GE(apart.norm(), 0.15);
      EXPECT_LE(apart.norm(), 0.35);
    }
  }
  // Some stops freeze the step with the feet apart: the steps are tested.
  EXPECT_GT(stepped, 0);
  std::printf("%s: %d settling steps over 19 stops\n", name, stepped);
}

TEST(SettlingStep, AWalkerWhoBeginsStandingDoesNotStep) {
  static const auto library = MotionLibrary::load(testing::source_dir() / "assets" / "motion");
  ASSERT_TRUE(library) << library.error().what();
  for (const char* spec :
       {"accel 0.8\nspeed 1.2\nhold 1\nstraight 4\nhold 1\n", "accel 0.8\nspeed 1.2\nstraight 4\nhold 1\n"}) {
    auto trajectory = parse_path_spec(spec, "start.path", 30.0);
    ASSERT_TRUE(trajectory) << trajectory.error().what();
    auto result = animate_locomotion(*trajectory, *library);
    ASSERT_TRUE(result) << result.error().what();
    for (const SettlingStep& step : result->settling_steps) EXPECT_GT(step.first, 60) << spec;
  }
}

TEST(SettlingStep, EveryStopOfTheProjectsLibraryEndsStandingOnFlatFeetSideBySide) {
  static const auto library = MotionLibrary::load(testing::source_dir() / "assets" / "motion");
  ASSERT_TRUE(library) << library.error().what();
  expect_stops_end_standing(*library, "project library");
}

TEST(SettlingStep, EveryStopOfTheBandaiNamcoLibraryEndsStandingOnFlatFeetSideBySide) {
  EUGENE_REQUIRE_SHARED();
  static const auto library = MotionLibrary::load(testing::shared_dir() / "mocap" / "bandai-namco-2");
  ASSERT_TRUE(library) << library.error().what();
  expect_stops_end_standing(*library, "Bandai Namco");
}

}  // namespace
}  // namespace eugene::locomotion
