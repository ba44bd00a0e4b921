// Unit and up-axis conversion: the rotation to Z up, FK equivariance, and the
// guesses measured on real captures (Bandai Namco, CMU conversions).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "core/files.h"
#include "core/rng.h"
#include "mocap/bvh.h"
#include "mocap/roles.h"
#include "mocap/units.h"
#include "tests/support/test_paths.h"

namespace eugene::mocap {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> bvh_files(const fs::path& dir) {
  std::vector<fs::path> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".bvh") files.push_back(entry.path());
  }
  std::ranges::sort(files);
  return files;
}

double median(std::vector<double> values) {
  std::ranges::sort(values);
  return values[values.size() / 2];
}

// Heights above the floor [m], the floor being the lowest foot joint level of the clip.
struct Heights {
  double floor = 0.0;               // [m, world z]
  double pelvis = 0.0, head = 0.0;  // medians over frames [m above the floor]
};

Heights measure_heights(const Clip& clip) {
  const auto roles = find_roles(clip.skeleton);
  EXPECT_TRUE(roles.has_value()) << clip.name;
  if (!roles) return {};
  const int feet[] = {roles->left_leg.ankle, roles->left_leg.toe, roles->right_leg.ankle,
                      roles->right_leg.toe};
  std::vector<double> pelvis, head;
  double floor = HUGE_VAL;
  std::vector<Vec3> p;
  for (const Pose& pose : clip.frames) {
    joint_positions(clip.skeleton, pose, p);
    for (int foot : feet) {
      if (foot >= 0) floor = std::min(floor, p[foot].z());
    }
    pelvis.push_back(p[roles->pelvis].z());
    head.push_back(p[roles->head].z());
  }
  return {floor, median(pelvis) - floor, median(head) - floor};
}

TEST(UpAxis, RotationTakesTheUpAxisToZ) {
  EXPECT_TRUE((up_axis_to_z_up(UpAxis::kX) * Vec3::UnitX()).isApprox(Vec3::UnitZ(), 1e-15));
  EXPECT_TRUE((up_axis_to_z_up(UpAxis::kY) * Vec3::UnitY()).isApprox(Vec3::UnitZ(), 1e-15));
  EXPECT_TRUE((up_axis_to_z_up(UpAxis::kZ) * Vec3::UnitZ()).isApprox(Vec3::UnitZ(), 1e-15));
  // Right-handed: a proper rotation, never a mirror.
  for (UpAxis axis : {UpAxis::kX, UpAxis::kY, UpAxis::kZ}) {
    EXPECT_NEAR(up_axis_to_z_up(axis).toRotationMatrix().determinant(), 1.0, 1e-15);
  }
}

Clip random_clip(core::Rng& rng) {
  Clip clip;
  clip.name = "random";
  const int parents[] = {-1, 0, 1, 2, 1, 0, 5};
  for (int j = 0; j < 7; ++j) {
    Joint joint;
    joint.name = "j" + std::to_string(j);
    joint.parent = parents[j];
    joint.offset = Vec3(rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-20, 20));
    if (j == 3) joint.end_site = Vec3(1, 2, 3);
    clip.skeleton.joints.push_back(joint);
  }
  for (int f = 0; f < 5; ++f) {
    Pose pose = rest_pose(clip.skeleton);
    for (int j = 0; j < 7; ++j) {
      pose.rotations[j] =
          Quat(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
    }
    pose.translations[0] = Vec3(rng.uniform(-100, 100), rng.uniform(-100, 100), rng.uniform(-100, 100));
    pose.translations[4] += Vec3(rng.uniform(-1, 1), 0, 0);  // an animated non-root translation
    clip.frames.push_back(pose);
  }
  return clip;
}

TEST(ApplyConversion, WorldPositionsAreScaledAndRotated) {
  core::Rng rng(11);
  for (UpAxis axis : {UpAxis::kX, UpAxis::kY, UpAxis::kZ}) {
    const Clip raw = random_clip(rng);
    Clip converted = raw;
    apply_conversion(converted, 0.01, axis);
    const Quat r = up_axis_to_z_up(axis);
    for (int f = 0; f < raw.frame_count(); ++f) {
      const auto before = forward_kinematics(raw.skeleton, raw.frames[f]);
      const auto after = forward_kinematics(converted.skeleton, converted.frames[f]);
      for (int j = 0; j < raw.skeleton.size(); ++j) {
        EXPECT_TRUE(after[j].translation().isApprox(r * (0.01 * before[j].translation()), 1e-12));
        EXPECT_TRUE(after[j].linear().isApprox(
            (r * Quat(before[j].linear()) * r.conjugate()).toRotationMatrix(), 1e-12));
      }
    }
    EXPECT_TRUE(converted.skeleton.joints[3].end_site->isApprox(r * Vec3(0.01, 0.02, 0.03), 1e-15));
  }
}

// The raw clip: file units and axes, nothing converted.
Clip read_raw(const fs::path& path) {
  BvhReadOptions options;
  options.metres_per_unit = 1.0;
  options.up_axis = UpAxis::kZ;
  auto result = read_bvh(path, options);
  EXPECT_TRUE(result.has_value()) << result.error().what();
  return result ? result->clip : Clip{};
}

TEST(GuessConversion, BandaiNamcoIsCentimetresYUp) {
  EUGENE_REQUIRE_SHARED();
  const auto files = bvh_files(testing::shared_dir() / "mocap" / "bandai-namco-2");
  ASSERT_EQ(files.size(), 14u);
  for (const fs::path& path : files) {
    const auto read = read_bvh(path);
    ASSERT_TRUE(read.has_value()) << read.error().what();
    const FrameConversion& c = read->conversion;
    EXPECT_EQ(c.unit_name, "cm") << path << ": " << c.reason;
    EXPECT_EQ(c.up_axis, UpAxis::kY) << path << ": " << c.reason;
    EXPECT_TRUE(c.unit_guessed && c.up_guessed);
    EXPECT_EQ(read->clip.skeleton.size(), 22);
    EXPECT_EQ(read->clip.fps, 30.0);
    const Heights h = measure_heights(read->clip);
    std::printf("%s: %s | floor %.3f m, Hips %.3f m, Head %.3f m above it\n", path.filename().c_str(),
                c.reason.c_str(), h.floor, h.pelvis, h.head);
    EXPECT_GT(h.pelvis, 0.80) << path;
    EXPECT_LT(h.pelvis, 0.90) << path;
    EXPECT_GT(h.head, 1.30) << path;
    EXPECT_LT(h.head, 1.40) << path;
    // The files' floor is at 0: the toes come down to about 2 cm.
    EXPECT_GT(h.floor, 0.0) << path;
    EXPECT_LT(h.floor, 0.05) << path;
    // joint_Root never moves; Hips carries the motion.
    const Clip& clip = read->clip;
    for (const Pose& pose : clip.frames) EXPECT_LT(pose.translations[0].norm(), 1e-12);
  }
}

void expect_cmu(const fs::path& path, int joints) {
  const auto read = read_bvh(path);
  ASSERT_TRUE(read.has_value()) << read.error().what();
  const FrameConversion& c = read->conversion;
  EXPECT_EQ(c.unit_name, "cmu (0.05644 m)") << path << ": " << c.reason;
  EXPECT_EQ(c.up_axis, UpAxis::kY) << path << ": " << c.reason;
  EXPECT_EQ(read->clip.skeleton.size(), joints);
  EXPECT_EQ(read->clip.fps, 120.0);
  const Heights h = measure_heights(read->clip);
  std::printf("%s: %s | floor %.3f m, pelvis %.3f m, head %.3f m above it\n", path.filename().c_str(),
              c.reason.c_str(), h.floor, h.pelvis, h.head);
  // The CMU subject is tall (pelvis about 1 m), and the files' floor is only
  // roughly at 0: the lowest toe joint is between -1 and +3.5 cm.
  EXPECT_GT(h.pelvis, 0.95) << path;
  EXPECT_LT(h.pelvis, 1.05) << path;
  EXPECT_GT(h.head, 1.35) << path;
  EXPECT_LT(h.head, 1.47) << path;
  EXPECT_GT(h.floor, -0.02) << path;
  EXPECT_LT(h.floor, 0.04) << path;
}

TEST(GuessConversion, CmuConversionsAreCmuUnitsYUp) {
  EUGENE_REQUIRE_SHARED();
  const auto files = bvh_files(testing::shared_dir() / "mocap" / "cmu");
  ASSERT_EQ(files.size(), 3u);
  for (const fs::path& path : files) expect_cmu(path, 31);
}

const fs::path kAssimpBvh = "/usr/share/assimp/models/BVH";

TEST(GuessConversion, AssimpTestModels) {
  if (!fs::is_directory(kAssimpBvh)) GTEST_SKIP() << "Debian's assimp-testmodels is not installed";
  expect_cmu(kAssimpBvh / "01_01.bvh", 31);
  expect_cmu(kAssimpBvh / "01_03.bvh", 31);
  // Boxing_Toes.bvh declares 3069 frames but holds 3070: refused where the extra values start.
  const fs::path boxing_path = kAssimpBvh / "Boxing_Toes.bvh";
  const auto refused = read_bvh(boxing_path);
  ASSERT_FALSE(refused.has_value());
  EXPECT_EQ(refused.error().what(),
            boxing_path.string() +
                ":3199: more values than channels x frames (66 x 3069): '27.973049' is one "
                "too many");
  // Without its extra line it is a boxing capture in centimetres, Y up.
  auto text = core::read_file(boxing_path, 1u << 24);
  ASSERT_TRUE(text.has_value());
  text->resize(text->rfind("27.973049"));
  const auto boxing = parse_bvh(*text, boxing_path.string());
  ASSERT_TRUE(boxing.has_value()) << boxing.error().what();
  EXPECT_EQ(boxing->conversion.unit_name, "cm") << boxing->conversion.reason;
  EXPECT_EQ(boxing->conversion.up_axis, UpAxis::kY) << boxing->conversion.reason;
  EXPECT_EQ(boxing->clip.fps, 100.0);
  const Heights h = measure_heights(boxing->clip);
  std::printf(
      "Boxing_Toes.bvh without its extra frame: %s | floor %.3f m, pelvis %.3f m, head %.3f m above it\n",
      boxing->conversion.reason.c_str(), h.floor, h.pelvis, h.head);
}

// The raw Bandai clip re-expressed in every other unit and up axis is recognised.
TEST(GuessConversion, RecoversEveryUnitAndAxisFromMotion) {
  EUGENE_REQUIRE_SHARED();
  const Clip raw =
      read_raw(testing::shared_dir() / "mocap" / "bandai-namco-2" / "dataset-2_walk_active_001.bvh");
  struct Case {
    double metres_per_unit;
    const char* name;
  };
  for (const Case unit : {Case{1.0, "m"}, Case{0.01, "cm"}, Case{0.001, "mm"}, Case{0.0254, "in"},
                          Case{0.0254 / 0.45, "cmu (0.05644 m)"}}) {
    for (UpAxis axis : {UpAxis::kX, UpAxis::kY, UpAxis::kZ}) {
      // Raw file (cm, Y up) -> metres, Z up -> the test's unit and axis.
      Clip file = raw;
      apply_conversion(file, 0.01, UpAxis::kY);
      const Quat to_file = up_axis_to_z_up(axis).conjugate();
      for (Joint& joint : file.skeleton.joints) joint.offset = to_file * joint.offset / unit.metres_per_unit;
      for (Pose& pose : file.frames) {
        for (Vec3& t : pose.translations) t = to_file * t / unit.metres_per_unit;
        for (Quat& q : pose.rotations) q = to_file * q * to_file.conjugate();
      }
      const FrameConversion c = guess_conversion(file);
      EXPECT_EQ(c.unit_name, unit.name) << c.reason;
      EXPECT_EQ(c.up_axis, axis) << c.reason;
      EXPECT_NEAR(c.posed_height_units * unit.metres_per_unit, 1.301, 0.001) << c.reason;
    }
  }
}

TEST(GuessConversion, FallsBackToChainTipsWithoutRoles) {
  EUGENE_REQUIRE_SHARED();
  Clip raw = read_raw(testing::shared_dir() / "mocap" / "bandai-namco-2" / "dataset-2_walk_elderly_001.bvh");
  for (int j = 0; j < raw.skeleton.size(); ++j) raw.skeleton.joints[j].name = "bone" + std::to_string(j);
  ASSERT_FALSE(find_roles(raw.skeleton).has_value());
  const FrameConversion c = guess_conversion(raw);
  EXPECT_EQ(c.unit_name, "cm") << c.reason;
  EXPECT_EQ(c.up_axis, UpAxis::kY) << c.reason;
  EXPECT_NE(c.reason.find("chain tips"), std::string::npos) << c.reason;
}

TEST(GuessConversion, GivenValuesAreKept) {
  EUGENE_REQUIRE_SHARED();
  BvhReadOptions options;
  options.metres_per_unit = 0.02;
  options.up_axis = UpAxis::kZ;
  const auto read = read_bvh(testing::shared_dir() / "mocap" / "cmu" / "35_07.bvh", options);
  ASSERT_TRUE(read.has_value()) << read.error().what();
  EXPECT_EQ(read->conversion.metres_per_unit, 0.02);
  EXPECT_EQ(read->conversion.unit_name, "given");
  EXPECT_FALSE(read->conversion.unit_guessed);
  EXPECT_EQ(read->conversion.up_axis, UpAxis::kZ);
  EXPECT_FALSE(read->conversion.up_guessed);
  EXPECT_NE(read->conversion.reason.find("(given)"), std::string::npos);
  EXPECT_EQ(read->conversion.reason.find('\n'), std::string::npos);

  options.metres_per_unit = 0.01;  // a candidate's value keeps its name
  options.up_axis.reset();
  const auto cm = read_bvh(testing::shared_dir() / "mocap" / "cmu" / "35_07.bvh", options);
  ASSERT_TRUE(cm.has_value());
  EXPECT_EQ(cm->conversion.unit_name, "cm");
  EXPECT_EQ(cm->conversion.up_axis, UpAxis::kY);
  EXPECT_TRUE(cm->conversion.up_guessed);
}

}  // namespace
}  // namespace eugene::mocap
