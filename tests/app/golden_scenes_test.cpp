// Golden frames of the built-in scenes, end to end as a user makes them:
// `eugene animate NAME`, `eugene render` of chosen frames with the scene's
// camera, `eugene compare` against tests/golden/NAME_frame_NNNN.png. And the
// outputs byte for byte: every file of the run (plan.json without its
// timings; report.json holds timings only) and the rendered frames hash to
// tests/golden/NAME_outputs.txt, so a change meant to leave the motion alone
// (a re-cut of the code) proves it does.
// EUGENE_UPDATE_GOLDENS=1 rewrites both instead (tests/golden/README.md).

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/hash.h"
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

// "file hash" lines, sorted by file, for every output of the run and every frame.
std::string output_hashes(const fs::path& run, const fs::path& frames) {
  std::set<std::string> lines;
  const auto add = [&](const std::string& name, const std::string& bytes) {
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(core::fnv1a(bytes)));
    lines.insert(name + " " + hex);
  };
  for (const auto& entry : fs::directory_iterator(run)) {
    const std::string name = entry.path().filename().string();
    if (name == "report.json") continue;
    std::string bytes = testing::slurp(entry.path());
    if (name == "plan.json") {
      auto plan = nlohmann::ordered_json::parse(bytes);
      plan.erase("timings_s");
      bytes = plan.dump(1);
    }
    add(name, bytes);
  }
  for (const auto& entry : fs::directory_iterator(frames))
    add("frames/" + entry.path().filename().string(), testing::slurp(entry.path()));
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

class BuiltinSceneGolden : public ::testing::TestWithParam<Golden> {};

TEST_P(BuiltinSceneGolden, FramesMatchTheirGoldens) {
  const Golden g = GetParam();
  const std::string name = g.scene;
  const fs::path dir = testing::temp_dir("golden_" + name);
  const auto run = eugene("animate " + name + " -o " + quoted(dir / "run") + " --quiet --time-budget 600",
                          "golden_run_" + name);
  ASSERT_EQ(run.status, 0) << run.err;
  const auto render = eugene("render " + quoted(dir / "run") + " --frames " + g.frames +
                                 " --size 320x240 --camera overview -o " + quoted(dir / "frames"),
                             "golden_render_" + name);
  ASSERT_EQ(render.status, 0) << render.err;
  const char* update = std::getenv("EUGENE_UPDATE_GOLDENS");
  const fs::path hashes = testing::source_dir() / "tests" / "golden" / (name + "_outputs.txt");
  const std::string hashed = output_hashes(dir / "run", dir / "frames");
  if (update && std::string(update) == "1") {
    std::ofstream(hashes, std::ios::binary) << hashed;
  } else {
    EXPECT_EQ(hashed, testing::slurp(hashes))
        << "outputs differ from " << hashes << " (run in " << dir << ")";
  }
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
                         ::testing::Values(Golden{"mariachi", "0,108,252"}, Golden{"pizza", "0,140,282"},
                                           Golden{"columns", "0,200,284"}, Golden{"factory", "0,150,323"}),
                         [](const auto& param_info) { return std::string(param_info.param.scene); });

}  // namespace
}  // namespace eugene
