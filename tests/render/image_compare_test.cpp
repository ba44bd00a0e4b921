#include "render/image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/files.h"
#include "core/rng.h"
#include "tests/support/test_paths.h"

namespace eugene::render {
namespace {

namespace fs = std::filesystem;

// A picture with structure at several scales (stripes, a gradient, a disc).
Image pattern(int width = 160, int height = 120) {
  Image image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = image.at(x, y);
      const bool disc = (x - 100) * (x - 100) + (y - 60) * (y - 60) < 30 * 30;
      p[0] = static_cast<std::uint8_t>(disc ? 220 : 40 + x);
      p[1] = static_cast<std::uint8_t>(((x / 6) % 2) ? 200 : 60);
      p[2] = static_cast<std::uint8_t>(30 + y);
    }
  return image;
}

Image filled(int width, int height, std::uint8_t value) {
  Image image(width, height);
  std::fill(image.rgb.begin(), image.rgb.end(), value);
  return image;
}

TEST(ImageCompare, IdenticalPicturesPassWithSsimOne) {
  const Image a = pattern();
  const auto result = compare_images(a, a);
  ASSERT_TRUE(result.has_value());
  EXPECT_TRUE(result->pass);
  EXPECT_EQ(result->differing, 0.0);
  EXPECT_EQ(result->max_difference, 0.0);
  EXPECT_DOUBLE_EQ(result->ssim, 1.0);
  EXPECT_TRUE(result->reason.empty());
  // The SSIM computation itself (not the shortcut for equal pictures) gives 1.
  EXPECT_NEAR(ssim(a, a), 1.0, 1e-12);
}

TEST(ImageCompare, SsimOfFlatPicturesIsTheLuminanceTerm) {
  // Flat windows have no variance, so SSIM = (2 mx my + C1) / (mx^2 + my^2 + C1).
  const double c1 = (0.01 * 255) * (0.01 * 255);
  for (const auto& [u, v] : {std::pair{100, 120}, {10, 200}, {255, 0}}) {
    const double expected = (2.0 * u * v + c1) / (1.0 * u * u + 1.0 * v * v + c1);
    EXPECT_NEAR(ssim(filled(40, 30, u), filled(40, 30, v)), expected, 1e-9) << u << " vs " << v;
  }
}

TEST(ImageCompare, SsimIsSymmetricAndFallsWithNoise) {
  const Image a = pattern();
  core::Rng rng(7);
  Image light = a, heavy = a;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) {
    light.rgb[i] =
        static_cast<std::uint8_t>(std::clamp(a.rgb[i] + std::lround(2.0 * rng.normal()), 0L, 255L));
    heavy.rgb[i] =
        static_cast<std::uint8_t>(std::clamp(a.rgb[i] + std::lround(25.0 * rng.normal()), 0L, 255L));
  }
  EXPECT_NEAR(ssim(a, heavy), ssim(heavy, a), 1e-12);
  EXPECT_GT(ssim(a, light), ssim(a, heavy));
  EXPECT_LT(ssim(a, heavy), 0.9);
  EXPECT_LE(ssim(a, light), 1.0);
}

TEST(ImageCompare, SmallNoiseWithinToleranceStillPasses) {
  const Image a = pattern();
  Image b = a;
  core::Rng rng(3);
  for (std::uint8_t& c : b.rgb)
    c = static_cast<std::uint8_t>(
        std::clamp(static_cast<int>(c) + static_cast<int>(rng.below(9)) - 4, 0, 255));
  const auto result = compare_images(a, b);
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(result->differing, 0.0);  // no channel moved by more than 4
  EXPECT_LE(result->max_difference, 4.0 / 255.0 + 1e-12);
  EXPECT_GT(result->ssim, 0.99);
  EXPECT_TRUE(result->pass) << result->reason;
}

TEST(ImageCompare, AShiftedPictureFailsOnPixelsAndSsim) {
  const Image a = pattern();
  Image shifted = a;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) std::copy_n(a.at(std::max(0, x - 3), y), 3, shifted.at(x, y));
  const auto result = compare_images(a, shifted);
  ASSERT_TRUE(result.has_value());
  EXPECT_FALSE(result->pass);
  EXPECT_GT(result->differing, 0.01);
  EXPECT_LT(result->ssim, 0.99);
  EXPECT_NE(result->reason.find("% of pixels differ"), std::string::npos) << result->reason;
  EXPECT_NE(result->reason.find("SSIM"), std::string::npos) << result->reason;
}

TEST(ImageCompare, EachThresholdFailsOnItsOwn) {
  const Image a = pattern();
  {
    // One pixel off by 27/255: under 1 % differing, SSIM nearly 1, but too large.
    Image b = a;
    b.at(10, 10)[1] = static_cast<std::uint8_t>(a.at(10, 10)[1] + 27);
    const auto result = compare_images(a, b);
    ASSERT_TRUE(result.has_value());
    EXPECT_FALSE(result->pass);
    EXPECT_NEAR(result->max_difference, 27.0 / 255.0, 1e-12);
    EXPECT_EQ(result->reason.find("% of pixels"), std::string::npos) << result->reason;
    EXPECT_NE(result->reason.find("a pixel differs by 27/255"), std::string::npos) << result->reason;
    // 26/255 is still allowed.
    b.at(10, 10)[1] = static_cast<std::uint8_t>(a.at(10, 10)[1] + 26);
    EXPECT_TRUE(compare_images(a, b)->pass);
  }
  {
    // 2 % of pixels off by 5/255 in one channel: only the share fails.
    Image b = a;
    const int count = a.width * a.height / 50;
    for (int i = 0; i < count; ++i) {
      std::uint8_t* p = b.at((i * 7) % a.width, (i * 7) / a.width);
      p[2] = static_cast<std::uint8_t>(p[2] > 128 ? p[2] - 5 : p[2] + 5);
    }
    const auto result = compare_images(a, b);
    ASSERT_TRUE(result.has_value());
    EXPECT_FALSE(result->pass);
    EXPECT_NEAR(result->differing, static_cast<double>(count) / (a.width * a.height), 1e-12);
    EXPECT_GT(result->ssim, 0.99);
    EXPECT_EQ(result->reason.find("SSIM"), std::string::npos) << result->reason;
    EXPECT_EQ(result->reason.find("a pixel"), std::string::npos) << result->reason;
  }
}

TEST(ImageCompare, SizesMustMatch) {
  const auto result = compare_images(pattern(160, 120), pattern(120, 160));
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().code, core::ErrorCode::kBadInput);
}

TEST(ImageCompare, PngRoundTripsAndTheDiffMarksChangedPixels) {
  const fs::path dir = testing::temp_dir("image-compare");
  const Image a = pattern();
  ASSERT_TRUE(write_png(dir / "a.png", a).has_value());
  const auto back = read_png(dir / "a.png");
  ASSERT_TRUE(back.has_value()) << back.error().what();
  EXPECT_EQ(*back, a);
  Image b = a;
  b.at(5, 7)[0] = static_cast<std::uint8_t>(a.at(5, 7)[0] + 40);
  const Image diff = diff_image(a, b);
  // The changed pixel is red; unchanged ones are grey.
  EXPECT_GT(diff.at(5, 7)[0], diff.at(5, 7)[1] + 100);
  EXPECT_EQ(diff.at(6, 7)[0], diff.at(6, 7)[1]);
  EXPECT_EQ(diff.at(6, 7)[1], diff.at(6, 7)[2]);
  // Unreadable input is named.
  ASSERT_TRUE(core::write_file_atomic(dir / "junk.png", "not a picture").has_value());
  const auto junk = read_png(dir / "junk.png");
  ASSERT_FALSE(junk.has_value());
  EXPECT_EQ(junk.error().code, core::ErrorCode::kBadInput);
  EXPECT_NE(junk.error().what().find("junk.png"), std::string::npos);
}

}  // namespace
}  // namespace eugene::render
