// `eugene render RUN --contact-sheet`: one PNG, a row per frame and two
// close-ups per actor (hips up, feet), each showing the actor.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "render/image.h"
#include "tests/support/run_eugene.h"
#include "tests/support/test_paths.h"

namespace eugene {
namespace {

namespace fs = std::filesystem;

using testing::eugene;
using testing::quoted;

// Share of a tile's pixels in the mannequin's orange (red well above blue).
double actor_share(const render::Image& sheet, int x0, int y0, int w, int h) {
  int actor = 0;
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) {
      const std::uint8_t* p = sheet.at(x, y);
      actor += p[0] > p[2] + 60 && p[0] > p[1] + 20;
    }
  return static_cast<double>(actor) / (w * h);
}

TEST(ContactSheet, ARowPerFrameAndBothCloseUpsOfEachActorShowIt) {
  const fs::path dir = testing::temp_dir("contact_sheet");
  const auto run = eugene("animate columns -o " + quoted(dir / "run") + " --quiet", "sheet_run");
  ASSERT_EQ(run.status, 0) << run.err;
  const fs::path sheet = dir / "sheet.png";
  const auto made = eugene("render " + quoted(dir / "run") +
                               " --frames 0,120,284 --size 160x120 --contact-sheet -o " + quoted(sheet),
                           "sheet");
  ASSERT_EQ(made.status, 0) << made.err;
  auto image = render::read_png(sheet);
  ASSERT_TRUE(image) << image.error().what();
  // columns: two porters, so four tiles a row; three frames.
  ASSERT_EQ(image->width, 4 * 160);
  ASSERT_EQ(image->height, 3 * 120);
  for (int row = 0; row < 3; ++row)
    for (int column = 0; column < 4; ++column)
      EXPECT_GT(actor_share(*image, column * 160, row * 120, 160, 120), 0.03)
          << "row " << row << " tile " << column;

  // The same input gives the same bytes.
  const auto again =
      eugene("render " + quoted(dir / "run") + " --frames 0,120,284 --size 160x120 --contact-sheet -o " +
                 quoted(dir / "again.png"),
             "sheet_again");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(testing::slurp(sheet), testing::slurp(dir / "again.png"));

  // Refused before any work, nothing written: a frame past the end, a video beside it, a folder as -o.
  const auto late = eugene("render " + quoted(dir / "run") +
                               " --frames 285 --size 160x120 --contact-sheet -o " + quoted(dir / "late.png"),
                           "sheet_late");
  EXPECT_EQ(late.status, 64) << late.err;
  EXPECT_FALSE(fs::exists(dir / "late.png"));
  const auto video =
      eugene("render " + quoted(dir / "run") + " --frames 0 --size 160x120 --contact-sheet --video " +
                 quoted(dir / "v.mp4") + " -o " + quoted(dir / "v.png"),
             "sheet_video");
  EXPECT_EQ(video.status, 64) << video.err;
  EXPECT_FALSE(fs::exists(dir / "v.png"));
  const auto folder = eugene("render " + quoted(dir / "run") +
                                 " --frames 0 --size 160x120 --contact-sheet -o " + quoted(dir / "run"),
                             "sheet_folder");
  EXPECT_EQ(folder.status, 73) << folder.err;
}

}  // namespace
}  // namespace eugene
