#include "exporters/velocity_space_plot.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "core/files.h"
#include "core/rng.h"
#include "tests/support/test_paths.h"

namespace eugene::exporters {
namespace {

locomotion::VelocitySpace walking_space() {
  core::Rng rng(5);
  std::vector<locomotion::VelocityPoint> points;
  for (int i = 0; i < 14; ++i) {
    const double v = rng.uniform(0.5, 1.6), omega = rng.uniform(0.0, 1.1);
    points.push_back({2 * i, v, omega, "walk#" + std::to_string(i)});
    points.push_back({2 * i + 1, v, -omega, "walk#" + std::to_string(i) + "m"});
  }
  points.push_back({100, points[4].v, points[4].omega, "duplicate of 4"});
  return *locomotion::VelocitySpace::build(points);
}

// A turn that speeds up and leaves the hull at the end.
std::vector<core::Vec2> trace() {
  std::vector<core::Vec2> out;
  for (int i = 0; i <= 60; ++i) {
    const double s = i / 60.0;
    out.emplace_back(0.7 + 1.2 * s, 0.9 * std::sin(2.0 * core::kPi * s));
  }
  return out;
}

cv::Mat decode(const std::string& png) {
  return cv::imdecode(std::vector<unsigned char>(png.begin(), png.end()), cv::IMREAD_COLOR);
}

TEST(VelocitySpacePlot, RendersAPngOfTheRequestedSizeWithEveryCycleVisible) {
  const locomotion::VelocitySpace space = walking_space();
  VelocityPlotSettings settings;
  settings.width = 900;
  settings.height = 640;
  const auto png = render_velocity_space_png(space, trace(), settings);
  ASSERT_TRUE(png) << png.error().message;
  ASSERT_GT(png->size(), 8u);
  EXPECT_EQ(png->substr(1, 3), "PNG");
  const cv::Mat img = decode(*png);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 900);
  EXPECT_EQ(img.rows, 640);
  const VelocityPlotLayout layout = velocity_plot_layout(space, trace(), settings);
  for (const locomotion::VelocityPoint& p : space.points()) {
    const auto [x, y] = layout.pixel(p.v, p.omega);
    ASSERT_TRUE(x >= layout.left && x <= layout.right && y >= layout.top && y <= layout.bottom);
    const cv::Vec3b bgr = img.at<cv::Vec3b>(y, x);
    EXPECT_EQ((Rgb{bgr[2], bgr[1], bgr[0]}), kCycleColour) << "cycle " << p.id;
  }
  // Not a blank page: the hull fill, edges and text change a good share of pixels.
  int white = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) white += img.at<cv::Vec3b>(y, x) == cv::Vec3b(255, 255, 255);
  EXPECT_LT(white, img.rows * img.cols * 3 / 4);
}

TEST(VelocitySpacePlot, SameInputsGiveTheSameBytesAndTheFileHoldsThem) {
  const locomotion::VelocitySpace space = walking_space();
  const auto a = render_velocity_space_png(space, trace());
  const auto b = render_velocity_space_png(space, trace());
  ASSERT_TRUE(a && b);
  EXPECT_EQ(*a, *b);
  const auto path = testing::temp_dir("velocity_space_plot") / "velocity_space.png";
  ASSERT_TRUE(write_velocity_space_png(path, space, trace()));
  EXPECT_EQ(*core::read_file(path, 1 << 24), *a);
  // Without a trace the picture differs, and stays decodable.
  const auto plain = render_velocity_space_png(space, {});
  ASSERT_TRUE(plain);
  EXPECT_NE(*plain, *a);
  EXPECT_FALSE(decode(*plain).empty());
}

TEST(VelocitySpacePlot, RefusesBadSizesAndTraces) {
  const locomotion::VelocitySpace space = walking_space();
  VelocityPlotSettings tiny;
  tiny.width = 10;
  EXPECT_EQ(render_velocity_space_png(space, {}, tiny).error().code, core::ErrorCode::kBadInput);
  EXPECT_EQ(render_velocity_space_png(space, {core::Vec2(1.0, NAN)}).error().code,
            core::ErrorCode::kBadInput);
}

}  // namespace
}  // namespace eugene::exporters
