// Golden frames of the built-in scenes, end to end as a user makes them:
// `eugene animate NAME`, `eugene render` of chosen frames with the scene's
// camera, `eugene compare` against tests/golden/NAME_frame_NNNN.png.
// EUGENE_UPDATE_GOLDENS=1 rewrites the goldens instead (tests/golden/README.md).

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/run_eugene.h"
#include "tests/support/test_paths.h"

namespace eugene {
namespace {

namespace fs = std::filesystem;

using testing::eugene;
using testing::quoted;

struct Golden {
  const char* scene;
  const char* frames;  // the first, a middle and the last frame of the run
};

class BuiltinSceneGolden : public ::testing::TestWithParam<Golden> {};

TEST_P(BuiltinSceneGolden, FramesMatchTheirGoldens) {
  const Golden g = GetParam();
  const std::string name = g.scene;
  const fs::path dir = testing::temp_dir("golden_" + name);
  const auto run = eugene("animate " + name + " -o " + quoted(dir / "run") + " --quiet --time-budget 600",
                          "golden_run_" + name);
  ASSERT_EQ(run.status, 0) << run.err;
  const auto render =
      eugene("render " + quoted(dir / "run") + " --frames " + g.frames +
                 " --size 320x240 --camera overview -o " + quoted(dir / "frames"),
             "golden_render_" + name);
  ASSERT_EQ(render.status, 0) << render.err;
  const char* update = std::getenv("EUGENE_UPDATE_GOLDENS");
  for (const auto& entry : fs::directory_iterator(dir / "frames")) {
    const fs::path golden =
        testing::source_dir() / "tests" / "golden" / (name + "_" + entry.path().filename().string());
    if (update && std::string(update) == "1") {
      fs::copy_file(entry.path(), golden, fs::copy_options::overwrite_existing);
      continue;
    }
    ASSERT_TRUE(fs::exists(golden)) << golden << " is missing (create it with EUGENE_UPDATE_GOLDENS=1)";
    const fs::path diff = dir / ("diff_" + entry.path().filename().string());
    const auto compared =
        eugene("compare " + quoted(golden) + " " + quoted(entry.path()) + " --diff " + quoted(diff),
               "golden_compare_" + name);
    EXPECT_EQ(compared.status, 0) << golden.filename() << ": " << compared.out << compared.err << "rendered "
                                  << entry.path() << ", difference " << diff;
  }
}

INSTANTIATE_TEST_SUITE_P(Thesis, BuiltinSceneGolden,
                         ::testing::Values(Golden{"mariachi", "0,108,216"}, Golden{"pizza", "0,140,279"},
                                           Golden{"columns", "0,200,254"}, Golden{"factory", "0,150,293"}),
                         [](const auto& param_info) { return std::string(param_info.param.scene); });

}  // namespace
}  // namespace eugene
