#pragma once
// Where tests find their inputs. ../shared (third-party data) is optional:
// tests that need it call EUGENE_REQUIRE_SHARED() and are skipped with a clear
// message on a fresh clone without it.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace eugene::testing {

std::filesystem::path source_dir();  // the repository root
std::filesystem::path binary_dir();  // the build folder
std::filesystem::path shared_dir();  // ../shared, may not exist
bool have_shared();
std::filesystem::path test_data(const std::string& relative);  // tests/data/...
std::filesystem::path temp_dir(const std::string& name);       // fresh, under the build folder

}  // namespace eugene::testing

#define EUGENE_REQUIRE_SHARED()                                                       \
  do {                                                                                \
    if (!::eugene::testing::have_shared())                                            \
      GTEST_SKIP() << "needs ../shared (third-party mocap and assets), absent here: " \
                   << ::eugene::testing::shared_dir();                                \
  } while (0)
