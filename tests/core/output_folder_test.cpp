// Output folders are replaced only when they are ours, and what killed runs
// left beside them is cleaned up or restored; nobody else's file is touched.

#include "core/output_folder.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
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

// The hidden name a leftover of this host has (core/output_folder.h).
std::string leftover(const std::string& kind, long pid, const std::string& token) {
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  std::string name(host);
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '_';
  return ".out.eugene-" + kind + "." + name + "." + std::to_string(pid) + "." + token;
}

TEST(OutputFolder, LeftoversOfKilledRunsAreRemovedOrRestored) {
  const fs::path parent = testing::temp_dir("output_folder_leftovers");
  const fs::path dir = parent / "out";
  // A run killed while writing (the child leaves without its destructors).
  const pid_t child = ::fork();
  if (child == 0) {
    auto folder = OutputFolder::claim(dir);
    if (folder && folder->stage()) (void)write_file_atomic(*folder->stage() / "half.glb", "half");
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_EQ(entries(parent).size(), 1u) << "the killed run's staging folder";
  // A run killed between its two renames: DIR is gone, the previous output waits.
  ASSERT_TRUE(run_into(parent / "previous", "a.txt", "previous run"));
  const long gone = dead_pid();
  fs::rename(parent / "previous", parent / leftover("old", gone, "0123456789abcdef"));
  // Folders that merely look like leftovers are not ours: kept, whatever their name.
  const std::string theirs_old = leftover("old", gone, "fedcba9876543210");
  ASSERT_TRUE(run_into(parent / "theirs", "b.txt", "an output they added to"));
  std::ofstream(parent / "theirs" / "notes.txt") << "theirs";
  fs::rename(parent / "theirs", parent / theirs_old);
  const std::string theirs_partial = leftover("partial", gone, "00000000ffffffff");
  fs::create_directory(parent / theirs_partial);
  std::ofstream(parent / theirs_partial / kOutputMarker) << "eugene output folder\nstaging another\n";
  // A live process's staging folder is kept.
  const std::string live = leftover("partial", ::getpid(), "aaaaaaaaaaaaaaaa");
  fs::create_directory(parent / live);

  auto folder = OutputFolder::claim(dir);
  ASSERT_TRUE(folder) << folder.error().what();
  EXPECT_EQ(slurp(dir / "a.txt"), "previous run");  // restored before anything else
  EXPECT_EQ(entries(parent), (std::set<std::string>{"out", theirs_old, theirs_partial, live}));
  EXPECT_EQ(slurp(parent / theirs_old / "notes.txt"), "theirs");
}

}  // namespace
}  // namespace eugene::core
