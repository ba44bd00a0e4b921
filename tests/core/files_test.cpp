#include "core/files.h"

#include <filesystem>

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

}  // namespace
}  // namespace eugene::core
