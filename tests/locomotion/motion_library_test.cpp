#include "locomotion/motion_library.h"

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "mocap/bvh.h"
#include "tests/support/test_paths.h"

namespace eugene::locomotion {
namespace {

std::filesystem::path bandai_dir() { return testing::shared_dir() / "mocap" / "bandai-namco-2"; }

mocap::Clip bandai_clip(const std::string& stem) {
  auto bvh = mocap::read_bvh(bandai_dir() / (stem + ".bvh"));
  EXPECT_TRUE(bvh) << bvh.error().what();
  return bvh->clip;
}

constexpr const char* kWalk = "dataset-2_walk_active_001";
constexpr const char* kTurn = "dataset-2_walk-turn-left_active_001";

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(MotionLibrary, CyclesAreAlignedAtTheHeelStrikesAndLoop) {
  EUGENE_REQUIRE_SHARED();
  auto library = MotionLibrary::build({bandai_clip(kWalk), bandai_clip(kTurn)});
  ASSERT_TRUE(library) << library.error().what();
  const int n = library->phase_samples();
  const int joints = library->joint_count();
  ASSERT_GE(library->cycles().size(), 6u);
  for (const LibraryCycle& c : library->cycles()) {
    ASSERT_EQ(c.rotations.size(), static_cast<std::size_t>(n * joints));
    ASSERT_EQ(c.contacts.size(), static_cast<std::size_t>(n));
    EXPECT_GT(c.period, 0.5);
    EXPECT_NEAR(c.stride / c.period, c.v, 0.2 * c.v) << c.label;
    // Phase 0 is the left heel strike, 0.5 the right one (within a sample).
    const auto planted = [&](int k, unsigned char bits) { return (c.contacts[(k + n) % n] & bits) != 0; };
    EXPECT_TRUE(planted(0, kLeftHeel) || planted(1, kLeftHeel)) << c.label;
    EXPECT_TRUE(planted(n / 2, kRightHeel) || planted(n / 2 + 1, kRightHeel)) << c.label;
    EXPECT_FALSE(planted(n / 4, kRightHeel | kRightToe)) << c.label << ": right foot swings before 0.5";
    // The loop closes: the last sample is as near the first as neighbours are.
    double worst_step = 0.0, wrap_step = 0.0;
    for (int j = 0; j < joints; ++j) {
      for (int k = 1; k < n; ++k) {
        worst_step = std::max(worst_step, core::rotation_angle_between(c.rotations[(k - 1) * joints + j],
                                                                       c.rotations[k * joints + j]));
      }
      wrap_step = std::max(wrap_step,
                           core::rotation_angle_between(c.rotations[(n - 1) * joints + j], c.rotations[j]));
    }
    EXPECT_LE(wrap_step, 1.5 * worst_step) << c.label;
  }
}

TEST(MotionLibrary, MirroredCyclesTurnTheOtherWay) {
  EUGENE_REQUIRE_SHARED();
  MotionLibrarySettings settings;
  auto with = MotionLibrary::build({bandai_clip(kTurn), bandai_clip(kWalk)}, settings);
  settings.add_mirrored = false;
  auto without = MotionLibrary::build({bandai_clip(kTurn), bandai_clip(kWalk)}, settings);
  ASSERT_TRUE(with) << with.error().what();
  ASSERT_TRUE(without) << without.error().what();
  EXPECT_GT(with->cycles().size(), without->cycles().size());
  double most_left = 0.0, most_right = 0.0;
  for (const LibraryCycle& c : without->cycles()) most_left = std::max(most_left, c.omega);
  for (const LibraryCycle& c : with->cycles()) {
    if (c.mirrored) most_right = std::min(most_right, c.omega);
  }
  EXPECT_GT(most_left, 0.5);
  EXPECT_NEAR(most_right, -most_left, 0.6);  // the mirror cuts cycles at its own heel strikes
  // The hull now spans both turning directions, for the planner.
  EXPECT_TRUE(with->hull().contains(1.42, 0.4));
  EXPECT_TRUE(with->hull().contains(1.42, -0.4));
}

TEST(MotionLibrary, ExclusionsDropClipsAndSingleCycles) {
  EUGENE_REQUIRE_SHARED();
  const std::vector<mocap::Clip> clips = {bandai_clip(kWalk), bandai_clip(kTurn)};
  MotionLibrarySettings settings;
  settings.add_mirrored = false;
  auto all = MotionLibrary::build(clips, settings);
  ASSERT_TRUE(all);
  const LibraryCycle dropped = all->cycles().front();
  settings.exclude_cycles = {{dropped.clip, dropped.cycle_index}};
  auto one_less = MotionLibrary::build(clips, settings);
  ASSERT_TRUE(one_less);
  EXPECT_EQ(one_less->cycles().size() + 1, all->cycles().size());
  for (const LibraryCycle& c : one_less->cycles()) {
    EXPECT_FALSE(c.clip == dropped.clip && c.cycle_index == dropped.cycle_index);
  }
  settings.exclude_cycles.clear();
  settings.exclude_clips = {kTurn};
  auto walk_only = MotionLibrary::build(clips, settings);
  ASSERT_TRUE(walk_only);
  for (const LibraryCycle& c : walk_only->cycles()) EXPECT_EQ(c.clip, kWalk);
  EXPECT_TRUE(contains(walk_only->summary(), "excluded by settings"));
}

TEST(MotionLibrary, RefusesTooFewCyclesSayingWhichClipsWereUsedAndWhy) {
  EUGENE_REQUIRE_SHARED();
  mocap::Clip walk = bandai_clip(kWalk);
  mocap::Clip other = walk;
  other.name = "renamed";
  other.skeleton.joints[3].name = "SomethingElse";  // another skeleton
  MotionLibrarySettings settings;
  settings.add_mirrored = false;
  for (int c = 2; c < 20; ++c) settings.exclude_cycles.push_back({kWalk, c});
  // The other skeleton has fewer cycles still, so it is the one left out.
  for (int c = 1; c < 20; ++c) settings.exclude_cycles.push_back({"renamed", c});
  auto library = MotionLibrary::build({walk, other}, settings);
  ASSERT_FALSE(library);
  EXPECT_EQ(library.error().code, core::ErrorCode::kBadInput);
  const std::string& message = library.error().message;
  EXPECT_TRUE(contains(message, "at least 3")) << message;
  EXPECT_TRUE(contains(message, std::string(kWalk) + ": 2 cycles")) << message;
  EXPECT_TRUE(contains(message, "renamed: not used (different skeleton")) << message;
}

TEST(MotionLibrary, RefusesClipsWithoutLegRoles) {
  EUGENE_REQUIRE_SHARED();
  mocap::Clip walk = bandai_clip(kWalk);
  for (mocap::Joint& joint : walk.skeleton.joints)
    joint.name = "j_" + std::to_string(&joint - walk.skeleton.joints.data());
  auto library = MotionLibrary::build({walk});
  ASSERT_FALSE(library);
  EXPECT_TRUE(contains(library.error().message, "joint roles missing")) << library.error().message;
}

TEST(MotionLibrary, LoadsADirectoryAndRefusesAnEmptyOne) {
  EUGENE_REQUIRE_SHARED();
  auto library = MotionLibrary::load(bandai_dir());
  ASSERT_TRUE(library) << library.error().what();
  EXPECT_GE(library->cycles().size(), 100u);
  EXPECT_EQ(library->clip_uses().size(), 14u);
  const auto empty = testing::temp_dir("motion_library_empty");
  auto none = MotionLibrary::load(empty);
  ASSERT_FALSE(none);
  EXPECT_EQ(none.error().code, core::ErrorCode::kBadInput);
  EXPECT_TRUE(contains(none.error().message, "no .bvh files")) << none.error().message;
}

// The skeleton most usable cycles share decides, not the first file: a CMU
// capture named to sort first among the project's own clips is left out,
// and says why.
TEST(MotionLibrary, TheSkeletonMostCyclesShareIsTheLibrarys) {
  EUGENE_REQUIRE_SHARED();
  const auto dir = testing::temp_dir("motion_library_mixed");
  std::filesystem::copy_file(testing::shared_dir() / "mocap" / "cmu" / "35_07.bvh", dir / "a_cmu_35_07.bvh");
  const auto own = testing::source_dir() / "assets" / "motion";
  int own_clips = 0;
  for (const auto& entry : std::filesystem::directory_iterator(own)) {
    if (entry.path().extension() != ".bvh") continue;
    std::filesystem::copy_file(entry.path(), dir / entry.path().filename());
    ++own_clips;
  }
  auto library = MotionLibrary::load(dir);
  ASSERT_TRUE(library) << library.error().what();
  auto reference = MotionLibrary::load(own);
  ASSERT_TRUE(reference) << reference.error().what();
  EXPECT_EQ(library->skeleton().size(), reference->skeleton().size());
  EXPECT_EQ(library->cycles().size(), reference->cycles().size());
  ASSERT_EQ(library->clip_uses().size(), static_cast<std::size_t>(own_clips + 1));
  const ClipUse& cmu = library->clip_uses().front();
  EXPECT_EQ(cmu.clip, "a_cmu_35_07");
  EXPECT_EQ(cmu.cycles_used, 0);
  EXPECT_TRUE(contains(cmu.note, "different skeleton from")) << cmu.note;
}

}  // namespace
}  // namespace eugene::locomotion
