// Work run in a child process comes back as its result or as an error the
// caller can print: a crash, a runaway allocation, a hang or a flood of
// output in the child never takes the caller down.

#include "core/isolated.h"

#include <csignal>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace eugene::core {
namespace {

TEST(Isolated, ResultsAndErrorsComeBackWhole) {
  std::string big(3'000'000, 'x');
  big[1'234'567] = 'y';
  auto ok = run_isolated([&]() -> Result<std::string> { return big; }, "big");
  ASSERT_TRUE(ok) << ok.error().what();
  EXPECT_EQ(*ok, big);
  auto failed = run_isolated(
      []() -> Result<std::string> { return bad_input("mesh.dae", 12, "no triangles"); }, "mesh.dae");
  ASSERT_FALSE(failed);
  EXPECT_EQ(failed.error().what(), "mesh.dae:12: no triangles");
  EXPECT_EQ(failed.error().code, ErrorCode::kBadInput);
}

TEST(Isolated, AnErrorCodeTheCliDoesNotDocumentBecomesInternal) {
  auto odd = run_isolated(
      []() -> Result<std::string> {
        return std::unexpected(Error{static_cast<ErrorCode>(139), "odd", "", 0});
      },
      "odd.obj");
  ASSERT_FALSE(odd);
  EXPECT_EQ(odd.error().code, ErrorCode::kInternal);
  EXPECT_EQ(odd.error().what(), "odd.obj: odd");
}

TEST(Isolated, ACrashIsAnErrorNamingTheSignal) {
  auto crashed = run_isolated(
      []() -> Result<std::string> {
        std::raise(SIGSEGV);
        return std::string("unreachable");
      },
      "crash.glb");
  ASSERT_FALSE(crashed);
  EXPECT_EQ(crashed.error().code, ErrorCode::kBadInput);
  // A sanitizer build reports the crash itself and exits 1 instead of dying by the signal.
  EXPECT_TRUE(crashed.error().what() == "crash.glb: crashed (SIGSEGV)" ||
              crashed.error().what() == "crash.glb: crashed (exit status 1)")
      << crashed.error().what();
}

TEST(Isolated, AnExceptionIsAnError) {
  auto thrown =
      run_isolated([]() -> Result<std::string> { throw std::runtime_error("parser gave up"); }, "x");
  ASSERT_FALSE(thrown);
  EXPECT_EQ(thrown.error().message, "parser gave up");
}

TEST(Isolated, AHangIsKilledAtTheTimeLimit) {
  IsolationLimits limits;
  limits.max_seconds = 0.5;
  auto hung = run_isolated(
      []() -> Result<std::string> {
        for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
      },
      "spin.ply", limits);
  ASSERT_FALSE(hung);
  EXPECT_EQ(hung.error().what(), "spin.ply: took longer than 0.5 s");
}

TEST(Isolated, TooMuchOutputIsCutOff) {
  IsolationLimits limits;
  limits.max_result_bytes = 1000;
  auto flood = run_isolated([]() -> Result<std::string> { return std::string(100'000, 'z'); }, "f", limits);
  ASSERT_FALSE(flood);
  EXPECT_EQ(flood.error().message, "sent back more than 1000 bytes");
}

#if !defined(__SANITIZE_ADDRESS__)
TEST(Isolated, ARunawayAllocationStopsAtTheMemoryLimit) {
  IsolationLimits limits;
  limits.max_extra_memory = std::size_t{256} << 20;
  auto greedy = run_isolated(
      []() -> Result<std::string> {
        std::vector<std::vector<char>> hoard;
        for (;;) hoard.emplace_back(std::size_t{64} << 20, 'm');
      },
      "greedy.ply", limits);
  ASSERT_FALSE(greedy);
  EXPECT_EQ(greedy.error().what(), "greedy.ply: ran out of its memory limit");
}
#endif

}  // namespace
}  // namespace eugene::core
