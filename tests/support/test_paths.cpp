#include "tests/support/test_paths.h"

#include <cstdlib>

#include <unistd.h>

namespace eugene::testing {

namespace fs = std::filesystem;

fs::path source_dir() {
  const char* dir = std::getenv("EUGENE_SOURCE_DIR");
  return dir ? fs::path(dir) : fs::path(EUGENE_SOURCE_DIR_DEFAULT);
}

fs::path binary_dir() {
  const char* dir = std::getenv("EUGENE_BINARY_DIR");
  return dir ? fs::path(dir) : fs::path(EUGENE_BINARY_DIR_DEFAULT);
}

fs::path shared_dir() {
  if (const char* dir = std::getenv("EUGENE_SHARED_DIR")) return dir;
  return source_dir().parent_path() / "shared";
}

bool have_shared() { return fs::is_directory(shared_dir() / "mocap"); }

fs::path test_data(const std::string& relative) { return source_dir() / "tests" / "data" / relative; }

fs::path temp_dir(const std::string& name) {
  // ctest runs tests of one executable in parallel processes: the pid keeps
  // their scratch folders apart.
  const fs::path dir = binary_dir() / "test-tmp" / (name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace eugene::testing
