// Every malformed BVH input is refused with one `path:line: reason` line:
// kBadInput, the right line, a reason that names the problem; never a crash.

#include <algorithm>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/files.h"
#include "mocap/bvh.h"
#include "tests/support/test_paths.h"

namespace eugene::mocap {
namespace {

namespace fs = std::filesystem;

struct BadCase {
  const char* file;  // tests/data/bvh/bad/<file>.bvh
  int line;
  const char* reason;
};

// Lines refer to the files as committed; most are small edits of good/base.bvh.
constexpr BadCase kBadCases[] = {
    {"empty", 1, "file is empty"},
    {"binary_garbage", 3, "binary data"},
    {"missing_hierarchy", 1, "expected HIERARCHY"},
    {"missing_root", 2, "missing ROOT"},
    {"second_root", 25, "second ROOT"},
    {"missing_joint_name", 6, "without a joint name"},
    {"duplicate_joint_name", 15, "duplicate joint name 'Spine'"},
    {"unbalanced_braces", 25, "unbalanced braces"},
    {"eof_in_hierarchy", 16, "end of file inside the hierarchy"},
    {"offset_two_numbers", 8, "OFFSET needs 3 numbers, found 2"},
    {"offset_four_numbers", 8, "OFFSET needs 3 numbers, found 4"},
    {"channels_count_mismatch", 9, "does not match the 2 channel names"},
    {"unknown_channel", 9, "unknown channel 'Wrotation'"},
    {"too_many_channels", 5, "more than 6 channels"},
    {"repeated_axis", 9, "'Zrotation' is repeated"},
    {"channels_after_joint", 15, "CHANNELS after a child JOINT"},
    {"end_site_with_channels", 13, "End Site with channels"},
    {"end_site_with_children", 13, "End Site with children"},
    {"missing_motion", 24, "missing MOTION"},
    {"missing_frames", 26, "missing 'Frames:'"},
    {"missing_frame_time", 27, "missing 'Frame Time:'"},
    {"frames_negative", 26, "negative frame count"},
    {"frames_fractional", 26, "not a whole number"},
    {"frames_absurd", 26, "over the limit of 10000000"},
    {"frames_zero", 26, "no frames"},
    {"frame_time_zero", 27, "s is outside 0.0001 .. 10 s"},
    {"frame_time_negative", 27, "s is outside 0.0001 .. 10 s"},
    {"frame_time_nan", 27, "not a finite number"},
    {"frame_time_inf", 27, "not a finite number"},
    {"too_few_values", 30, "fewer values than channels x frames"},
    {"too_many_values", 30, "more values than channels x frames"},
    {"value_with_suffix", 29, "'1.0abc' is not a number"},
    {"value_with_comma", 29, "'1,5' is not a number"},
    {"value_nan", 29, "'nan' is not a finite number"},
    {"value_inf", 29, "'-inf' is not a finite number"},
    {"value_overflow", 29, "'1e400' is out of the range"},
    {"offset_overflow", 17, "'1e400' is out of the range"},
    {"missing_brace", 7, "expected '{' after JOINT Spine"},
};

void expect_bad_input(const core::Result<BvhClip>& result, const std::string& path, int line,
                      const std::string& reason) {
  ASSERT_FALSE(result.has_value()) << path << " was accepted";
  const core::Error& error = result.error();
  EXPECT_EQ(error.code, core::ErrorCode::kBadInput) << error.what();
  EXPECT_EQ(error.file, path);
  EXPECT_EQ(error.line, line) << error.what();
  const std::string prefix = path + ":" + std::to_string(line) + ": ";
  EXPECT_TRUE(error.what().starts_with(prefix)) << error.what() << "\n  expected to start with " << prefix;
  EXPECT_NE(error.message.find(reason), std::string::npos)
      << error.what() << "\n  expected to name: " << reason;
  EXPECT_EQ(error.what().find('\n'), std::string::npos) << "not one line: " << error.what();
}

class BadBvhFile : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadBvhFile, IsRefusedAtTheRightLineWithTheReason) {
  const BadCase& c = GetParam();
  const fs::path path = testing::test_data(std::string("bvh/bad/") + c.file + ".bvh");
  ASSERT_TRUE(fs::exists(path)) << path;
  expect_bad_input(read_bvh(path), path.string(), c.line, c.reason);
}

INSTANTIATE_TEST_SUITE_P(Files, BadBvhFile, ::testing::ValuesIn(kBadCases),
                         [](const auto& test) { return std::string(test.param.file); });

TEST(BadBvhFile, EveryFileInTheFolderIsInTheTable) {
  for (const auto& entry : fs::directory_iterator(testing::test_data("bvh/bad"))) {
    const std::string stem = entry.path().stem().string();
    bool listed = false;
    for (const BadCase& c : kBadCases) listed = listed || stem == c.file;
    EXPECT_TRUE(listed) << entry.path() << " has no expected line and reason";
  }
}

// Inputs too big to commit are generated here.
std::string joint_chain(int joints) {
  std::string text = "HIERARCHY\nROOT j0\n{\n\tOFFSET 0 0 0\n\tCHANNELS 3 Zrotation Xrotation Yrotation\n";
  for (int j = 1; j < joints; ++j) {
    text += "JOINT j" + std::to_string(j) + "\n{\nOFFSET 0 1 0\nCHANNELS 1 Zrotation\n";
  }
  text += std::string(static_cast<std::size_t>(joints), '}') + "\nMOTION\nFrames: 1\nFrame Time: 0.01\n";
  return text;
}

fs::path write_temp(const std::string& name, const std::string& text) {
  const fs::path path = testing::temp_dir("bvh_bad_input") / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(BadBvhGenerated, NestingDeeperThan256) {
  // Joint j >= 1 (depth j + 1) starts on line 6 + 4 (j - 1); j = 256 is the 257th level.
  const fs::path path = write_temp("too_deep.bvh", joint_chain(257));
  expect_bad_input(read_bvh(path), path.string(), 6 + 4 * 255, "nested deeper than the limit of 256");
}

TEST(BadBvhGenerated, MoreThan1024Joints) {
  // A wide skeleton: 1025 siblings under the root, one line each.
  std::string text = "HIERARCHY\nROOT root\n{\nOFFSET 0 0 0\nCHANNELS 1 Zrotation\n";
  for (int j = 1; j <= 1024; ++j) text += "JOINT j" + std::to_string(j) + " { OFFSET 0 1 0 }\n";
  text += "}\nMOTION\nFrames: 1\nFrame Time: 0.01\n0\n";
  const fs::path path = write_temp("too_many_joints.bvh", text);
  // The root is joint 1; sibling k is on line 5 + k, so the 1024th sibling is the 1025th joint.
  expect_bad_input(read_bvh(path), path.string(), 5 + 1024, "more than the limit of 1024 joints");
}

TEST(BadBvhGenerated, LineOverOneMebibyte) {
  std::ifstream in(testing::test_data("bvh/good/base.bvh"), std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Line 29 (frame 2) padded with spaces past the limit between two values.
  const auto line29 = text.find("2.5 91");
  text.insert(line29 + 3, std::string((1u << 20) + 10, ' '));
  const fs::path path = write_temp("long_line.bvh", text);
  expect_bad_input(read_bvh(path), path.string(), 29, "longer than the limit of 1048576 bytes");

  std::string long_token = text.substr(0, line29) + std::string((1u << 20) + 10, '7');
  const fs::path token_path = write_temp("long_token.bvh", long_token);
  expect_bad_input(read_bvh(token_path), token_path.string(), 29, "longer than the limit");
}

TEST(BadBvhGenerated, ClaimedFramesAreNotAllocatedBeforeTheyArrive) {
  // 6 million frames claimed in a few hundred bytes: refused at the end of the
  // file without reserving memory for the claim.
  std::ifstream in(testing::test_data("bvh/good/base.bvh"), std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("Frames: 3"), 9, "Frames: 6000000");
  const fs::path path = write_temp("claims_many_frames.bvh", text);
  expect_bad_input(read_bvh(path), path.string(), 30, "fewer values than channels x frames");
}

TEST(BadBvhGenerated, ValueLimitIsCheckedAtTheFrameCount) {
  std::ifstream in(testing::test_data("bvh/good/base.bvh"), std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  BvhReadOptions options;
  options.limits.max_values = 30;  // 3 frames x 12 channels = 36
  expect_bad_input(parse_bvh(text, "limited.bvh", options), "limited.bvh", 26, "over the limit of 30 values");
}

TEST(BadBvhGenerated, FileSizeLimit) {
  BvhReadOptions options;
  options.limits.max_file_bytes = 100;
  const auto result = read_bvh(testing::test_data("bvh/good/base.bvh"), options);
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().code, core::ErrorCode::kBadInput);
  EXPECT_NE(result.error().message.find("over the limit of 100"), std::string::npos);
}

TEST(BadBvhGenerated, MissingFileIsMissingInputNotBadInput) {
  const auto result = read_bvh(testing::test_data("bvh/no_such_file.bvh"));
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().code, core::ErrorCode::kMissingInput);
}

// Every prefix and many single-byte corruptions of a good file: each is either
// a clip or a kBadInput with a line inside the file, never a crash or a hang.
TEST(BadBvhGenerated, TruncationsAndCorruptionsNeverCrash) {
  std::ifstream in(testing::test_data("bvh/good/base.bvh"), std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto check = [&](const std::string& input) {
    const int lines = 1 + static_cast<int>(std::ranges::count(input, '\n') + std::ranges::count(input, '\r'));
    const auto result = parse_bvh(input, "fuzz.bvh");
    if (!result) {
      EXPECT_EQ(result.error().code, core::ErrorCode::kBadInput) << result.error().what();
      EXPECT_GE(result.error().line, 1) << result.error().what();
      EXPECT_LE(result.error().line, lines) << result.error().what();
    } else {
      EXPECT_TRUE(result->clip.validate().empty());
    }
  };
  for (std::size_t n = 0; n < text.size(); ++n) check(text.substr(0, n));
  const std::string replacements[] = {"\0", "{", "}", " ", "\n", "x", "-", "9", "\r"};
  for (std::size_t i = 0; i < text.size(); i += 3) {
    for (const std::string& r : replacements) {
      std::string corrupted = text;
      corrupted.replace(i, 1, r.empty() ? std::string(1, '\0') : r);
      check(corrupted);
    }
  }
}

}  // namespace
}  // namespace eugene::mocap
