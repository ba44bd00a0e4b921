// Output folders are replaced only when they are ours, and what killed runs
// left beside them is cleaned up or restored; nobody else's file is touched.

#include "core/output_folder.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "core/files.h"
#include "tests/support/test_paths.h"

namespace eugene::core {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename().string());
  return names;
}

// A pid no process holds any more: a child that has exited and been reaped.
long dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

// One whole run: claim, stage, a file, commit.
Result<void> run_into(const fs::path& dir, const std::string& file, const std::string& content) {
  auto folder = OutputFolder::claim(dir);
  if (!folder) return std::unexpected(folder.error());
  auto staged = folder->stage();
  if (!staged) return std::unexpected(staged.error());
  if (auto written = write_file_atomic(*staged / file, content); !written) return written;
  return folder->commit();
}

TEST(OutputFolder, ARunReplacesItsOwnEarlierOutputAndListsWhatItWrote) {
  const fs::path dir = testing::temp_dir("output_folder_own") / "out";
  ASSERT_TRUE(run_into(dir, "a.txt", "first"));
  EXPECT_EQ(entries(dir), (std::set<std::string>{".eugene-output", "a.txt"}));
  EXPECT_NE(slurp(dir / kOutputMarker).find("\na.txt\n"), std::string::npos);
  ASSERT_TRUE(run_into(dir, "b.txt", "second"));
  EXPECT_EQ(entries(dir), (std::set<std::string>{".eugene-output", "b.txt"}));
  EXPECT_EQ(entries(dir.parent_path()), std::set<std::string>{"out"});  // no staging or old folder left
}

TEST(OutputFolder, AnEmptyFolderAndATrailingSlashAreFine) {
  const fs::path parent = testing::temp_dir("output_folder_empty");
  fs::create_directory(parent / "out");
  ASSERT_TRUE(run_into(parent / "out/", "a.txt", "x"));
  EXPECT_EQ(slurp(parent / "out" / "a.txt"), "x");
  EXPECT_EQ(entries(parent), std::set<std::string>{"out"});
}

TEST(OutputFolder, ForeignFilesFoldersAndLinksAreRefusedAndLeftIntact) {
  const fs::path parent = testing::temp_dir("output_folder_foreign");
  std::ofstream(parent / "precious") << "precious";
  fs::create_directory(parent / "theirs");
  std::ofstream(parent / "theirs" / "notes.txt") << "notes";
  fs::create_directory_symlink(parent / "theirs", parent / "link");
  ::mkfifo((parent / "fifo").c_str(), 0600);
  for (const char* name : {"precious", "theirs", "link", "fifo"}) {
    const auto claimed = OutputFolder::claim(parent / name);
    ASSERT_FALSE(claimed) << name;
    EXPECT_EQ(claimed.error().code, ErrorCode::kCannotWrite) << name;
    EXPECT_EQ(claimed.error().file, (parent / name).string());
  }
  EXPECT_EQ(slurp(parent / "precious"), "precious");
  EXPECT_EQ(slurp(parent / "theirs" / "notes.txt"), "notes");
  EXPECT_TRUE(fs::is_symlink(parent / "link"));
  EXPECT_EQ(fs::symlink_status(parent / "fifo").type(), fs::file_type::fifo);
  const auto refused = OutputFolder::claim(parent / "theirs");
  EXPECT_NE(refused.error().message.find("is not an Eugene output folder ('notes.txt')"), std::string::npos)
      << refused.error().what();
}

TEST(OutputFolder, AFileAddedToAnEarlierOutputProtectsIt) {
  const fs::path dir = testing::temp_dir("output_folder_added") / "out";
  ASSERT_TRUE(run_into(dir, "a.txt", "x"));
  std::ofstream(dir / "mine.txt") << "mine";
  const auto claimed = OutputFolder::claim(dir);
  ASSERT_FALSE(claimed);
  EXPECT_NE(claimed.error().message.find("holds files no run of Eugene's wrote ('mine.txt')"),
            std::string::npos)
      << claimed.error().what();
  EXPECT_EQ(slurp(dir / "mine.txt"), "mine");
}

TEST(OutputFolder, EmptyNamesAndTheRootAreUsageErrors) {
  for (const char* name : {"", "/", "//"}) {
    const auto claimed = OutputFolder::claim(name);
    ASSERT_FALSE(claimed) << name;
    EXPECT_EQ(claimed.error().code, ErrorCode::kUsage) << name;
  }
}

TEST(OutputFolder, AnUncommittedRunLeavesNothing) {
  const fs::path dir = testing::temp_dir("output_folder_uncommitted") / "out";
  ASSERT_TRUE(run_into(dir, "a.txt", "kept"));
  {
    auto folder = OutputFolder::claim(dir);
    ASSERT_TRUE(folder);
    auto staged = folder->stage();
    ASSERT_TRUE(staged);
    ASSERT_TRUE(write_file_atomic(*staged / "b.txt", "lost"));
  }
  EXPECT_EQ(entries(dir.parent_path()), std::set<std::string>{"out"});
  EXPECT_EQ(slurp(dir / "a.txt"), "kept");
}

TEST(OutputFolder, LeftoversOfKilledRunsAreRemovedOrRestored) {
  const fs::path parent = testing::temp_dir("output_folder_leftovers");
  const fs::path dir = parent / "out";
  const long gone = dead_pid();
  // A run killed while writing: its staging folder, with the marker or empty.
  fs::create_directory(parent / ("out.partial-" + std::to_string(gone)));
  std::ofstream(parent / ("out.partial-" + std::to_string(gone)) / kOutputMarker) << "x\n";
  fs::create_directory(parent / ("out.partial-" + std::to_string(gone + 1000000)));
  // A run killed between its two renames: DIR is gone, the previous output waits.
  ASSERT_TRUE(run_into(parent / "previous", "a.txt", "previous run"));
  fs::rename(parent / "previous", parent / ("out.old-" + std::to_string(gone)));
  // Someone's folder that merely looks like a leftover is not ours: kept.
  fs::create_directory(parent / ("out.old-" + std::to_string(gone + 1)));
  std::ofstream(parent / ("out.old-" + std::to_string(gone + 1)) / "theirs.txt") << "theirs";
  // A live process's staging folder is kept.
  fs::create_directory(parent / ("out.partial-" + std::to_string(::getpid() + 0)));

  auto folder = OutputFolder::claim(dir);
  ASSERT_TRUE(folder) << folder.error().what();
  EXPECT_EQ(slurp(dir / "a.txt"), "previous run");  // restored before anything else
  EXPECT_EQ(entries(parent), (std::set<std::string>{"out", "out.old-" + std::to_string(gone + 1),
                                                    "out.partial-" + std::to_string(::getpid())}));
  EXPECT_EQ(slurp(parent / ("out.old-" + std::to_string(gone + 1)) / "theirs.txt"), "theirs");
}

}  // namespace
}  // namespace eugene::core
