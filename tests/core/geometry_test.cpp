#include "core/geometry.h"

#include <gtest/gtest.h>

namespace eugene::core {
namespace {

TEST(Geometry, WrapAngleLandsInHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_angle(3 * kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);
  EXPECT_NEAR(wrap_angle(2 * kPi + 0.25), 0.25, 1e-12);
  EXPECT_NEAR(wrap_angle(-0.5), -0.5, 1e-15);
}

TEST(Geometry, RotationAngleIgnoresQuaternionSign) {
  const Quat a(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
  const Quat b(Eigen::AngleAxisd(0.8, Vec3::UnitZ()));
  Quat minus_b = b;
  minus_b.coeffs() *= -1.0;
  EXPECT_NEAR(rotation_angle_between(a, b), 0.5, 1e-12);
  EXPECT_NEAR(rotation_angle_between(a, minus_b), 0.5, 1e-12);
}

TEST(Geometry, RotationAngleResolvesTinyAngles) {
  const Quat a(Eigen::AngleAxisd(0.3, Vec3::UnitX()));
  const Quat b = a * Quat(Eigen::AngleAxisd(1e-10, Vec3::UnitY()));
  EXPECT_NEAR(rotation_angle_between(a, b), 1e-10, 1e-16);
}

}  // namespace
}  // namespace eugene::core
