#include "render/video.h"

#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include "tests/support/test_paths.h"

namespace eugene::render {
namespace {

namespace fs = std::filesystem;

// A frame whose brightness encodes its index, to find it again after lossy coding.
Image frame(int index) {
  Image image(64, 48);
  for (std::uint8_t& c : image.rgb) c = static_cast<std::uint8_t>(20 + 20 * index);
  return image;
}

TEST(Video, FramesComeBackInOrderAtTheFrameRate) {
  const fs::path out = testing::temp_dir("video") / "walk.mp4";
  auto video = VideoFile::open(out, 64, 48, 30.0);
  ASSERT_TRUE(video.has_value()) << video.error().what();
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(video->add(frame(i)).has_value());
  EXPECT_FALSE(fs::exists(out));  // only the temporary until finished
  ASSERT_TRUE(video->finish().has_value());
  ASSERT_TRUE(fs::exists(out));

  cv::VideoCapture capture(out.string(), cv::CAP_FFMPEG);
  ASSERT_TRUE(capture.isOpened());
  EXPECT_NEAR(capture.get(cv::CAP_PROP_FPS), 30.0, 1e-6);
  EXPECT_EQ(capture.get(cv::CAP_PROP_FRAME_WIDTH), 64);
  EXPECT_EQ(capture.get(cv::CAP_PROP_FRAME_HEIGHT), 48);
  cv::Mat bgr;
  int count = 0;
  while (capture.read(bgr)) {
    EXPECT_NEAR(cv::mean(bgr)[1], 20.0 + 20.0 * count, 4.0) << "frame " << count;
    ++count;
  }
  EXPECT_EQ(count, 10);
}

TEST(Video, AnUnfinishedVideoLeavesNoFile) {
  const fs::path dir = testing::temp_dir("video-unfinished");
  {
    auto video = VideoFile::open(dir / "cut.mp4", 64, 48, 30.0);
    ASSERT_TRUE(video.has_value()) << video.error().what();
    ASSERT_TRUE(video->add(frame(0)).has_value());
    EXPECT_FALSE(video->add(Image(32, 32)).has_value());  // wrong size
  }
  EXPECT_TRUE(fs::is_empty(dir));
  const auto refused = VideoFile::open(dir / "missing" / "out.mp4", 64, 48, 30.0);
  ASSERT_FALSE(refused.has_value());
  EXPECT_EQ(refused.error().code, core::ErrorCode::kCannotWrite);
}

}  // namespace
}  // namespace eugene::render
