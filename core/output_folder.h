#pragma once
// An output folder that one run replaces as a whole (`eugene animate -o DIR`):
// built beside DIR under a temporary name and renamed into place at the end,
// so DIR holds either a complete run or the one before it. DIR is replaced
// only when it is absent, an empty folder, or an earlier run's output — a
// marker file, written by every run, lists each entry the run put there, and
// a folder holding anything else is never touched.

#include <filesystem>
#include <string>

#include "core/error.h"

namespace eugene::core {

// The marker's name inside an output folder.
inline constexpr const char* kOutputMarker = ".eugene-output";

class OutputFolder {
 public:
  // Before any work. Also tidies what killed runs left beside DIR: staging
  // folders (DIR.partial-PID) and replaced outputs (DIR.old-PID) of processes
  // that are gone are removed, or the newest replaced output is renamed back
  // when DIR itself is missing. kUsage for an empty name or the file system
  // root; kCannotWrite when DIR is a file, a link or a folder with entries no
  // run of Eugene's wrote.
  static Result<OutputFolder> claim(const std::filesystem::path& dir);

  OutputFolder(OutputFolder&& other) noexcept;
  OutputFolder& operator=(OutputFolder&&) = delete;
  ~OutputFolder();  // removes the staging folder of a run that did not commit

  // The staging folder, created empty beside DIR; files go there.
  Result<std::filesystem::path> stage();
  // Writes the marker listing the staging folder's entries, then replaces DIR
  // by it (DIR is checked again first: it may have changed during the run).
  Result<void> commit();

  const std::filesystem::path& dir() const { return dir_; }

 private:
  OutputFolder(std::filesystem::path dir, std::string display);
  std::filesystem::path dir_;     // absolute, no trailing separator
  std::string display_;           // as the user named it, for messages
  std::filesystem::path staged_;  // empty until stage()
};

}  // namespace eugene::core
