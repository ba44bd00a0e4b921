// The committed walking library is exactly what the generator makes, and each
// clip walks at its intended speed and turn rate with planted, unsliding feet.

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "mocap/gait.h"
#include "mocap/roles.h"
#include "tests/support/test_paths.h"
#include "tools/gaitgen/clip_stats.h"
#include "tools/gaitgen/gait_model.h"
#include "tools/gaitgen/library.h"

namespace eugene::gaitgen {
namespace {

std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(Gaitgen, RegeneratesTheCommittedAssetsByteForByte) {
  const auto dir = testing::temp_dir("gaitgen");
  auto written = write_library(dir);
  ASSERT_TRUE(written) << written.error().what();
  for (const auto& path : *written) {
    const auto committed = testing::source_dir() / "assets" / path.parent_path().filename() / path.filename();
    ASSERT_TRUE(std::filesystem::exists(committed)) << committed;
    EXPECT_TRUE(read_all(path) == read_all(committed)) << path.filename() << " differs from " << committed;
  }
}

TEST(Gaitgen, ClipsHitTheirSpeedAndTurnRateWithCleanContacts) {
  const MannequinDims dims = mannequin_dims();
  for (const WalkSpec& spec : default_library()) {
    auto clip = generate_walk(spec, dims);
    ASSERT_TRUE(clip) << clip.error().what();
    const WalkStats stats = measure_walk(*clip, dims);
    EXPECT_NEAR(stats.speed, spec.speed, 0.02 * spec.speed) << spec.name;
    EXPECT_NEAR(stats.turn_rate, spec.turn_rate, 0.01) << spec.name;
    EXPECT_LE(stats.feet.max_sole_slide, 0.001) << spec.name;  // 1 mm per frame
    EXPECT_LE(stats.feet.max_contact_height_error, 0.015) << spec.name;
    EXPECT_GE(stats.feet.min_sole_height, -0.015) << spec.name;
  }
}

TEST(Gaitgen, GaitAnalysisFindsTheIntendedVelocities) {
  const MannequinDims dims = mannequin_dims();
  for (const WalkSpec& spec : default_library()) {
    auto clip = generate_walk(spec, dims);
    ASSERT_TRUE(clip) << clip.error().what();
    auto roles = mocap::find_roles(clip->skeleton);
    ASSERT_TRUE(roles) << roles.error().what();
    auto gait = mocap::analyse_gait(*clip, *roles);
    ASSERT_TRUE(gait) << gait.error().what();
    ASSERT_GE(gait->cycles.size(), 3u) << spec.name;
    for (const mocap::GaitCycle& cycle : gait->cycles) {
      EXPECT_NEAR(cycle.v, spec.speed, 0.1 * spec.speed) << spec.name;
      EXPECT_NEAR(cycle.omega, spec.turn_rate, std::max(0.1 * std::abs(spec.turn_rate), 0.02)) << spec.name;
    }
  }
}

}  // namespace
}  // namespace eugene::gaitgen
