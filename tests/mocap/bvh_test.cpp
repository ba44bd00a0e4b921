// BVH reading and writing: what real files look like parses to the same clip,
// and what Eugene writes reads back to the same skeleton and poses.

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "core/files.h"
#include "core/rng.h"
#include "mocap/bvh.h"
#include "mocap/bvh_format.h"
#include "tests/support/test_paths.h"

namespace eugene::mocap {
namespace {

namespace fs = std::filesystem;

constexpr double kMetres = 1e-6;   // round-trip tolerance [m]
constexpr double kRadians = 1e-6;  // round-trip tolerance [rad]

// Precise for small angles, unlike an acos of the dot product (2e-8 rad floor).
double angle_between(const Quat& a, const Quat& b) {
  const Quat d = a.conjugate() * b;
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

void expect_same_clip(const Clip& a, const Clip& b, double metres = kMetres, double radians = kRadians) {
  ASSERT_EQ(a.skeleton.size(), b.skeleton.size());
  for (int j = 0; j < a.skeleton.size(); ++j) {
    const Joint& ja = a.skeleton.joints[j];
    const Joint& jb = b.skeleton.joints[j];
    EXPECT_EQ(ja.name, jb.name);
    EXPECT_EQ(ja.parent, jb.parent) << ja.name;
    EXPECT_LE((ja.offset - jb.offset).norm(), metres) << ja.name;
    ASSERT_EQ(ja.end_site.has_value(), jb.end_site.has_value()) << ja.name;
    if (ja.end_site) {
      EXPECT_LE((*ja.end_site - *jb.end_site).norm(), metres) << ja.name;
    }
  }
  EXPECT_NEAR(a.fps, b.fps, 1e-9);
  ASSERT_EQ(a.frame_count(), b.frame_count());
  for (int f = 0; f < a.frame_count(); ++f) {
    for (int j = 0; j < a.skeleton.size(); ++j) {
      EXPECT_LE((a.frames[f].translations[j] - b.frames[f].translations[j]).norm(), metres)
          << "frame " << f << " joint " << a.skeleton.joints[j].name;
      EXPECT_LE(angle_between(a.frames[f].rotations[j], b.frames[f].rotations[j]), radians)
          << "frame " << f << " joint " << a.skeleton.joints[j].name;
    }
  }
}

BvhReadOptions fixed(double metres_per_unit, UpAxis up) {
  BvhReadOptions options;
  options.metres_per_unit = metres_per_unit;
  options.up_axis = up;
  return options;
}

Clip read_or_fail(const fs::path& path, const BvhReadOptions& options = {}) {
  auto result = read_bvh(path, options);
  EXPECT_TRUE(result.has_value()) << result.error().what();
  return result ? std::move(result->clip) : Clip{};
}

TEST(BvhRead, BaseFileInMetresZUp) {
  const Clip clip = read_or_fail(testing::test_data("bvh/good/base.bvh"), fixed(0.01, UpAxis::kY));
  ASSERT_EQ(clip.skeleton.size(), 3);
  EXPECT_EQ(clip.name, "base");
  EXPECT_EQ(clip.skeleton.joints[1].name, "Spine");
  EXPECT_EQ(clip.skeleton.joints[2].parent, 0);
  EXPECT_EQ(clip.fps, 30.0);  // Frame Time 0.0333333
  const Quat r = up_axis_to_z_up(UpAxis::kY);
  // Y up -> Z up: (x, y, z) -> (x, -z, y).
  EXPECT_TRUE(clip.skeleton.joints[1].offset.isApprox(Vec3(0, 0, 0.1), 1e-15));
  EXPECT_TRUE(clip.skeleton.joints[2].end_site->isApprox(Vec3(0, 0, -0.4), 1e-15));
  EXPECT_TRUE(clip.frames[0].translations[0].isApprox(Vec3(0.015, 0.03, 0.9025), 1e-15));
  using bvh_format::axis_rotation;
  const Quat spine = axis_rotation(2, core::deg_to_rad(5)) * axis_rotation(0, core::deg_to_rad(15)) *
                     axis_rotation(1, core::deg_to_rad(-25));
  EXPECT_LE(angle_between(clip.frames[0].rotations[1], r * spine * r.conjugate()), 1e-14);
  EXPECT_TRUE(clip.validate().empty());
}

TEST(BvhRead, EveryGoodVariantParsesToTheSameClip) {
  const auto options = fixed(0.01, UpAxis::kY);
  const Clip base = read_or_fail(testing::test_data("bvh/good/base.bvh"), options);
  for (const char* name : {"crlf", "lone_cr", "bom", "no_final_newline", "tabs_and_trailing_spaces",
                           "six_channel_joints", "mixed_orders"}) {
    SCOPED_TRACE(name);
    const Clip clip = read_or_fail(testing::test_data(std::string("bvh/good/") + name + ".bvh"), options);
    expect_same_clip(base, clip, 1e-15, 1e-12);
  }
}

TEST(BvhFormat, EulerAnglesReproduceTheRotationInEveryOrder) {
  core::Rng rng(7);
  const std::array<std::array<int, 3>, 6> orders = {
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (const auto& axes : orders) {
    for (int i = 0; i < 2000; ++i) {
      // Every fourth sample sits at (or next to) gimbal lock.
      const double middle = i % 4 == 0 ? (i % 8 == 0 ? 1 : -1) * (core::kPi / 2 - (i % 3) * 1e-10)
                                       : rng.uniform(-core::kPi / 2, core::kPi / 2);
      const std::array<double, 3> angles = {rng.uniform(-core::kPi, core::kPi), middle,
                                            rng.uniform(-core::kPi, core::kPi)};
      Quat q = Quat::Identity();
      for (int k = 0; k < 3; ++k) q = q * bvh_format::axis_rotation(axes[k], angles[k]);
      const auto found = bvh_format::euler_angles(q, axes);
      Quat back = Quat::Identity();
      for (int k = 0; k < 3; ++k) back = back * bvh_format::axis_rotation(axes[k], found[k]);
      ASSERT_LE(angle_between(q, back), 1e-9) << axes[0] << axes[1] << axes[2] << " sample " << i;
      EXPECT_LE(std::abs(found[1]), core::kPi / 2 + 1e-12);
    }
  }
}

// A clip with random rotations and translations; joints with every rotation
// order, 6, 3, 2, 1 and no channels, and an End Site.
Clip random_clip(core::Rng& rng, int frames) {
  using enum Channel;
  const std::vector<std::vector<Channel>> layouts = {{kXpos, kYpos, kZpos, kZrot, kXrot, kYrot},
                                                     {kXrot, kYrot, kZrot},
                                                     {kXrot, kZrot, kYrot},
                                                     {kYrot, kXrot, kZrot},
                                                     {kYrot, kZrot, kXrot},
                                                     {kZrot, kYrot, kXrot},
                                                     {kXpos, kYpos, kZpos, kYrot, kZrot, kXrot},
                                                     {kZrot, kXrot},
                                                     {kYrot},
                                                     {}};
  const int parents[] = {-1, 0, 1, 2, 3, 1, 5, 0, 7, 8};  // depth-first, as BVH stores them
  Clip clip;
  clip.name = "random";
  clip.fps = 29.97;
  for (int j = 0; j < 10; ++j) {
    Joint joint;
    joint.name = "joint" + std::to_string(j);
    joint.parent = parents[j];
    joint.offset = Vec3(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3));
    joint.channels = layouts[static_cast<std::size_t>(j)];
    if (j == 4 || j == 9) joint.end_site = Vec3(rng.uniform(-0.1, 0.1), 0.05, 0);
    clip.skeleton.joints.push_back(joint);
  }
  for (int f = 0; f < frames; ++f) {
    Pose pose = rest_pose(clip.skeleton);
    for (int j = 0; j < 10; ++j) {
      pose.rotations[j] =
          Quat(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
    }
    pose.translations[0] = Vec3(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(0.5, 1.5));
    pose.translations[6] += Vec3(rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05), 0);
    clip.frames.push_back(pose);
  }
  return clip;
}

TEST(BvhWrite, RandomClipRoundTripsInEveryUnitAndAxis) {
  core::Rng rng(2026);
  const Clip clip = random_clip(rng, 40);
  struct Case {
    double units_per_metre;
    UpAxis up;
  };
  for (const Case c :
       {Case{100, UpAxis::kY}, Case{1, UpAxis::kZ}, Case{1000, UpAxis::kX}, Case{39.37, UpAxis::kY}}) {
    SCOPED_TRACE(c.units_per_metre);
    const std::string text = write_bvh(clip, {.units_per_metre = c.units_per_metre, .up_axis = c.up});
    auto back = parse_bvh(text, "random.bvh", fixed(1.0 / c.units_per_metre, c.up));
    ASSERT_TRUE(back.has_value()) << back.error().what();
    expect_same_clip(clip, back->clip);
    // Writing what was read keeps the layout chosen the first time.
    auto twice = parse_bvh(write_bvh(back->clip, {.units_per_metre = c.units_per_metre, .up_axis = c.up}),
                           "random.bvh", fixed(1.0 / c.units_per_metre, c.up));
    ASSERT_TRUE(twice.has_value());
    for (int j = 0; j < clip.skeleton.size(); ++j) {
      EXPECT_EQ(twice->clip.skeleton.joints[j].channels, back->clip.skeleton.joints[j].channels);
    }
    expect_same_clip(clip, twice->clip);
  }
}

TEST(BvhWrite, LayoutIsKeptWhenItCanExpressTheMotion) {
  core::Rng rng(5);
  Clip clip = random_clip(rng, 3);
  // Rotations that joint 8 (Yrotation only) and joint 7 (Zrotation Xrotation) can express.
  for (Pose& pose : clip.frames) {
    pose.rotations[8] = bvh_format::axis_rotation(1, rng.uniform(-3, 3));
    pose.rotations[7] =
        bvh_format::axis_rotation(2, rng.uniform(-1, 1)) * bvh_format::axis_rotation(0, rng.uniform(-1, 1));
  }
  const auto options = BvhWriteOptions{.units_per_metre = 1, .up_axis = UpAxis::kZ};
  auto back = parse_bvh(write_bvh(clip, options), "kept.bvh", fixed(1, UpAxis::kZ));
  ASSERT_TRUE(back.has_value()) << back.error().what();
  expect_same_clip(clip, back->clip);
  for (int j = 0; j < 9; ++j)
    EXPECT_EQ(back->clip.skeleton.joints[j].channels, clip.skeleton.joints[j].channels) << j;
  // The joint without channels gets the default rotation channels.
  using enum Channel;
  EXPECT_EQ(back->clip.skeleton.joints[9].channels, (std::vector{kZrot, kXrot, kYrot}));
  // An animated translation on a joint without position channels gets them added.
  Clip moved = clip;
  for (Pose& pose : moved.frames)
    pose.translations[8] += Vec3(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), 0);
  auto moved_back = parse_bvh(write_bvh(moved, options), "moved.bvh", fixed(1, UpAxis::kZ));
  ASSERT_TRUE(moved_back.has_value());
  expect_same_clip(moved, moved_back->clip);
  EXPECT_EQ(moved_back->clip.skeleton.joints[8].channels, (std::vector{kXpos, kYpos, kYrot}));
}

TEST(BvhWrite, EulerAnglesAreUnwrappedBetweenFrames) {
  Clip clip;
  Joint root;
  root.name = "root";
  root.channels = {Channel::kXpos, Channel::kYpos, Channel::kZpos,
                   Channel::kZrot, Channel::kXrot, Channel::kYrot};
  clip.skeleton.joints.push_back(root);
  for (int f = 0; f < 40; ++f) {
    Pose pose = rest_pose(clip.skeleton);
    pose.rotations[0] = bvh_format::axis_rotation(2, core::deg_to_rad(20.0 * f));  // 2.2 turns
    clip.frames.push_back(pose);
  }
  const std::string text = write_bvh(clip, {.units_per_metre = 1, .up_axis = UpAxis::kZ});
  std::istringstream last_line(text.substr(text.rfind('\n', text.size() - 2) + 1));
  double values[6] = {};
  for (double& v : values) last_line >> v;
  EXPECT_NEAR(values[3], 780.0, 1e-9);  // 39 x 20 degrees, no jump back to 60
  auto back = parse_bvh(text, "spin.bvh", fixed(1, UpAxis::kZ));
  ASSERT_TRUE(back.has_value());
  expect_same_clip(clip, back->clip);
}

void expect_file_round_trip(const fs::path& path, int joints) {
  const auto first = read_bvh(path);
  ASSERT_TRUE(first.has_value()) << first.error().what();
  ASSERT_EQ(first->clip.skeleton.size(), joints);
  const fs::path out = testing::temp_dir("bvh_round_trip") / path.filename();
  // Written in the file's own unit and axis, and in metres Z up.
  const BvhWriteOptions own{.units_per_metre = 1.0 / first->conversion.metres_per_unit,
                            .up_axis = first->conversion.up_axis};
  ASSERT_TRUE(save_bvh(out, first->clip, own).has_value());
  const auto again = read_bvh(out);  // guessed again
  ASSERT_TRUE(again.has_value()) << again.error().what();
  EXPECT_EQ(again->conversion.unit_name, first->conversion.unit_name);
  EXPECT_EQ(again->conversion.up_axis, first->conversion.up_axis);
  expect_same_clip(first->clip, again->clip);
  for (int j = 0; j < joints; ++j)
    EXPECT_EQ(again->clip.skeleton.joints[j].channels, first->clip.skeleton.joints[j].channels);

  const auto metres =
      parse_bvh(write_bvh(first->clip, {.units_per_metre = 1, .up_axis = UpAxis::kZ}), "m.bvh");
  ASSERT_TRUE(metres.has_value()) << metres.error().what();
  EXPECT_EQ(metres->conversion.unit_name, "m");
  EXPECT_EQ(metres->conversion.up_axis, UpAxis::kZ);
  expect_same_clip(first->clip, metres->clip);
}

TEST(BvhWrite, BandaiNamcoClipRoundTrips) {
  EUGENE_REQUIRE_SHARED();
  expect_file_round_trip(
      testing::shared_dir() / "mocap" / "bandai-namco-2" / "dataset-2_walk-turn-left_active_001.bvh", 22);
}

TEST(BvhWrite, CmuClipRoundTrips) {
  EUGENE_REQUIRE_SHARED();
  expect_file_round_trip(testing::shared_dir() / "mocap" / "cmu" / "69_25.bvh", 31);
}

TEST(BvhWrite, SaveReplacesTheFileWhole) {
  core::Rng rng(3);
  const fs::path dir = testing::temp_dir("bvh_save");
  const fs::path path = dir / "clip.bvh";
  std::ofstream(path) << "old content";
  const Clip clip = random_clip(rng, 4);
  ASSERT_TRUE(save_bvh(path, clip).has_value());
  const auto text = core::read_file(path, 1u << 20);
  ASSERT_TRUE(text.has_value());
  EXPECT_EQ(*text, write_bvh(clip));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);  // no temporary left

  Clip broken = clip;
  broken.frames.clear();
  const auto refused = save_bvh(dir / "broken.bvh", broken);
  ASSERT_FALSE(refused.has_value());
  EXPECT_FALSE(fs::exists(dir / "broken.bvh"));
}

}  // namespace
}  // namespace eugene::mocap
