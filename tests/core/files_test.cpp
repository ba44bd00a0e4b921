#include "core/files.h"

#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "tests/support/test_paths.h"

namespace eugene::core {
namespace {

namespace fs = std::filesystem;

TEST(Files, AtomicWriteReplacesContentAndLeavesNoTemporary) {
  const fs::path dir = testing::temp_dir("files_atomic");
  const fs::path file = dir / "out.txt";
  ASSERT_TRUE(write_file_atomic(file, "first"));
  ASSERT_TRUE(write_file_atomic(file, "second"));
  EXPECT_EQ(*read_file(file, 100), "second");
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(Files, TemporariesAreNewHiddenFilesWithNamesOfTheirOwn) {
  const fs::path dir = testing::temp_dir("files_temporary");
  auto a = create_temporary(dir, "clip", ".mp4");
  auto b = create_temporary(dir, "clip", ".mp4");
  ASSERT_TRUE(a) << a.error().what();
  ASSERT_TRUE(b) << b.error().what();
  EXPECT_NE(*a, *b);
  for (const fs::path& p : {*a, *b}) {
    EXPECT_TRUE(fs::is_regular_file(p));
    EXPECT_EQ(fs::file_size(p), 0u);
    EXPECT_TRUE(p.filename().string().starts_with(".clip.eugene-tmp."));
    EXPECT_EQ(p.extension(), ".mp4");
  }
  EXPECT_FALSE(create_temporary(dir / "absent", "clip", ".mp4"));
}

TEST(Files, ReadRefusesFilesOverTheCapBeforeReading) {
  const fs::path file = testing::temp_dir("files_cap") / "big.txt";
  ASSERT_TRUE(write_file_atomic(file, std::string(1000, 'x')));
  const auto result = read_file(file, 999);
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().code, ErrorCode::kBadInput);
  EXPECT_NE(result.error().what().find("over the limit"), std::string::npos);
}

TEST(Files, MissingFileIsMissingInput) {
  const auto result = read_file("/nonexistent/eugene/file.bvh", 100);
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().code, ErrorCode::kMissingInput);
  EXPECT_EQ(result.error().what(), "/nonexistent/eugene/file.bvh: no such file");
}

TEST(Files, WriteIntoAnUnwritablePlaceIsCannotWrite) {
  const auto result = write_file_atomic("/proc/eugene-cannot-write/out.txt", "x");
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().code, ErrorCode::kCannotWrite);
}

// An output name never replaces what is not a regular file: folders, devices,
// pipes and links stay as they were.
TEST(Files, WritesNeverReplaceFoldersDevicesPipesOrLinks) {
  const fs::path dir = testing::temp_dir("files_refuse");
  fs::create_directory(dir / "folder");
  std::ofstream(dir / "target") << "target";
  fs::create_symlink(dir / "target", dir / "link");
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  for (const fs::path& path : {dir / "folder", dir / "link", dir / "fifo", fs::path("/dev/null")}) {
    const auto written = write_file_atomic(path, "x");
    ASSERT_FALSE(written) << path;
    EXPECT_EQ(written.error().code, ErrorCode::kCannotWrite) << path;
    EXPECT_EQ(written.error().file, path.string());
  }
  EXPECT_TRUE(fs::is_directory(dir / "folder"));
  EXPECT_TRUE(fs::is_symlink(dir / "link"));
  EXPECT_EQ(*read_file(dir / "target", 100), "target");
  EXPECT_EQ(fs::symlink_status(dir / "fifo").type(), fs::file_type::fifo);
  EXPECT_EQ(fs::symlink_status("/dev/null").type(), fs::file_type::character);
  EXPECT_EQ(check_output_file("").error().code, ErrorCode::kUsage);
  EXPECT_EQ(check_output_file(dir.string() + "/new/").error().code, ErrorCode::kUsage);
  EXPECT_TRUE(check_output_file(dir / "new.txt"));
  EXPECT_TRUE(check_output_file(dir / "target"));
}

TEST(Files, ReadingADeviceOrPipeIsRefusedWithoutBlocking) {
  const fs::path fifo = testing::temp_dir("files_read_fifo") / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(read_file(fifo, 100).error().code, ErrorCode::kMissingInput);
  EXPECT_EQ(read_file("/dev/zero", 100).error().code, ErrorCode::kMissingInput);
}

TEST(Files, AnOutputThatIsItsInputIsAUsageError) {
  const fs::path dir = testing::temp_dir("files_not_input");
  std::ofstream(dir / "scene.yaml") << "scene";
  fs::create_hard_link(dir / "scene.yaml", dir / "hard.yaml");
  EXPECT_EQ(check_not_input(dir / "hard.yaml", dir / "scene.yaml", "scene file").error().code,
            ErrorCode::kUsage);
  EXPECT_TRUE(check_not_input(dir / "other.yaml", dir / "scene.yaml", "scene file"));
}

}  // namespace
}  // namespace eugene::core
