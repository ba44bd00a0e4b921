// The feet of the built-in scenes as exported: each actor's skinned mesh in
// scene.glb, posed frame by frame as a viewer poses it, must stand on the
// floor (z = 0) and not sink into it.

#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "render/glb_reader.h"
#include "tests/support/run_eugene.h"
#include "tests/support/test_paths.h"

namespace eugene::render {
namespace {

using testing::eugene;
using testing::quoted;

// [m] how far a sole may sink into the floor (issue 13's bound).
constexpr double kSink = 0.002;

// [m] the lowest vertex of a skinned mesh at frame f (a sole), posed by
// linear blend skinning as a viewer poses it.
double lowest_vertex(const SkinnedMesh& actor, int f) {
  double lowest = std::numeric_limits<double>::infinity();
  const auto& skin = actor.skin[std::min<std::size_t>(f, actor.skin.size() - 1)];
  for (std::size_t i = 0; i < actor.mesh.positions.size(); ++i) {
    core::Vec3 p = core::Vec3::Zero();
    for (const exporters::Influence& influence : actor.influences[i])
      if (influence.weight > 0.0) p += influence.weight * (skin[influence.joint] * actor.mesh.positions[i]);
    lowest = std::min(lowest, p.z());
  }
  return lowest;
}

class ExportedFeet : public ::testing::TestWithParam<const char*> {};

TEST_P(ExportedFeet, SolesRestOnTheFloor) {
  const std::string scene = GetParam();
  const auto dir = testing::temp_dir("exported_feet_" + scene);
  const auto run = eugene("animate " + scene + " -o " + quoted(dir / "out") + " --quiet", "feet_" + scene);
  ASSERT_EQ(run.status, 0) << run.err;
  auto read = read_gltf_scene(dir / "out" / "scene.glb");
  ASSERT_TRUE(read) << read.error().what();
  ASSERT_FALSE(read->skinned.empty());
  for (const SkinnedMesh& actor : read->skinned) {
    double deepest = 0.0;  // [m] below the floor
    int deepest_frame = -1, sinking = 0;
    for (int f = 0; f < read->frame_count; ++f) {
      const double sink = -lowest_vertex(actor, f);
      sinking += sink > kSink ? 1 : 0;
      if (sink > deepest) {
        deepest = sink;
        deepest_frame = f;
      }
    }
    std::printf("%s %s: %d of %d frames sink more than %.0f mm, at most %.1f mm (frame %d)\n", scene.c_str(),
                actor.mesh.name.c_str(), sinking, read->frame_count, 1000.0 * kSink, 1000.0 * deepest,
                deepest_frame);
    // Feet fitted to their joints' planted heights no longer sink 5-12 mm in
    // every stance frame, and since stops end with a settling step and a
    // standing hold no frame of the last step sinks either (up to 11 mm over
    // 5 frames before): the DESIGN §5 floor penetration within 2 mm.
    EXPECT_EQ(sinking, 0) << actor.mesh.name;
    EXPECT_LE(deepest, kSink) << actor.mesh.name << " frame " << deepest_frame;
  }
}

INSTANTIATE_TEST_SUITE_P(Thesis, ExportedFeet, ::testing::Values("mariachi", "pizza", "columns", "factory"));

}  // namespace
}  // namespace eugene::render
