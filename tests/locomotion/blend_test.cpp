#include "locomotion/blend.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/rng.h"
#include "tests/support/test_paths.h"

namespace eugene::locomotion {
namespace {

core::Quat random_rotation(core::Rng& rng) {
  core::Quat q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
  q.normalize();
  return q;
}

TEST(WeightedAverage, OfIdenticalQuaternionsIsThatQuaternionWhateverTheirSigns) {
  core::Rng rng(3);
  for (int i = 0; i < 50; ++i) {
    const core::Quat q = random_rotation(rng);
    core::Quat minus = q;
    minus.coeffs() *= -1.0;
    const std::vector<core::Quat> qs = {q, minus, q};
    const std::vector<double> ws = {0.2, 0.5, 0.3};
    EXPECT_LT(core::rotation_angle_between(weighted_average(qs, ws), q), 1e-7);
  }
}

TEST(WeightedAverage, OfTwoEqualWeightsIsTheSlerpMidpoint) {
  core::Rng rng(5);
  for (int i = 0; i < 50; ++i) {
    const core::Quat a = random_rotation(rng);
    const core::Quat b = a * core::Quat(Eigen::AngleAxisd(rng.uniform(0.0, 1.5), core::Vec3::UnitX()));
    const std::vector<core::Quat> qs = {a, b};
    const std::vector<double> ws = {0.5, 0.5};
    EXPECT_LT(core::rotation_angle_between(weighted_average(qs, ws), a.slerp(0.5, b)), 1e-7);
  }
}

TEST(WeightedAverage, IsContinuousInTheWeights) {
  core::Rng rng(11);
  const core::Quat a = random_rotation(rng);
  const core::Quat b = a * core::Quat(Eigen::AngleAxisd(0.6, core::Vec3::UnitY()));
  const core::Quat c = a * core::Quat(Eigen::AngleAxisd(0.5, core::Vec3::UnitZ()));
  const std::vector<core::Quat> qs = {a, b, c};
  core::Quat previous = a;
  // Walk the weights across the simplex, including through the point where
  // the largest weight changes hands: no jumps.
  for (int i = 0; i <= 1000; ++i) {
    const double t = i / 1000.0;
    const std::vector<double> ws = {1.0 - t, 0.6 * t, 0.4 * t};
    const core::Quat q = weighted_average(qs, ws);
    EXPECT_LT(core::rotation_angle_between(q, previous), 2e-3);
    previous = q;
  }
}

const MotionLibrary& bandai() {
  static const auto library = MotionLibrary::load(testing::shared_dir() / "mocap" / "bandai-namco-2");
  EXPECT_TRUE(library) << library.error().what();
  return *library;
}

TEST(BlendCycles, OneCycleAtASamplePhaseIsThatSample) {
  EUGENE_REQUIRE_SHARED();
  const MotionLibrary& library = bandai();
  BlendedSample out;
  const int joints = library.joint_count();
  const int n = library.phase_samples();
  const LibraryCycle& cycle = library.cycles()[3];
  for (int k = 0; k < n; k += 7) {
    const CycleWeight w{3, 1.0};
    blend_cycles(library, std::span(&w, 1), static_cast<double>(k) / n, out);
    for (int j = 0; j < joints; ++j) {
      EXPECT_LT(core::rotation_angle_between(out.rotations[j], cycle.rotations[k * joints + j]), 1e-7);
    }
    EXPECT_LT((out.pelvis_offset - cycle.pelvis_offset[k]).norm(), 1e-12);
  }
  const CycleWeight w{3, 1.0};
  EXPECT_DOUBLE_EQ(blended_period(library, std::span(&w, 1)), cycle.period);
  EXPECT_DOUBLE_EQ(blended_stride(library, std::span(&w, 1)), cycle.stride);
}

TEST(BlendCycles, IsContinuousInPhaseAcrossTheWrapAndInTheWeights) {
  EUGENE_REQUIRE_SHARED();
  const MotionLibrary& library = bandai();
  const int joints = library.joint_count();
  BlendedSample a, b;
  const std::vector<CycleWeight> weights = {{0, 0.5}, {7, 0.3}, {20, 0.2}};
  // Just before and just after phase 1 = 0.
  blend_cycles(library, weights, 1.0 - 1e-7, a);
  blend_cycles(library, weights, 0.0, b);
  for (int j = 0; j < joints; ++j)
    EXPECT_LT(core::rotation_angle_between(a.rotations[j], b.rotations[j]), 1e-4);
  EXPECT_LT((a.pelvis_offset - b.pelvis_offset).norm(), 1e-5);
  // A small change of weights gives a small change of pose.
  const std::vector<CycleWeight> nudged = {{0, 0.499}, {7, 0.301}, {20, 0.2}};
  blend_cycles(library, weights, 0.3, a);
  blend_cycles(library, nudged, 0.3, b);
  for (int j = 0; j < joints; ++j)
    EXPECT_LT(core::rotation_angle_between(a.rotations[j], b.rotations[j]), 1e-2);
}

}  // namespace
}  // namespace eugene::locomotion
