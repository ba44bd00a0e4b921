#pragma once
// An output folder that one run replaces as a whole (`eugene animate -o DIR`):
// built beside DIR under a hidden temporary name and renamed into place at
// the end, so DIR holds either a complete run or the one before it. DIR is
// replaced only when it is absent, an empty folder, or an earlier run's
// output — a marker file, written by every run, lists each entry the run put
// there — so a folder holding anything else is never replaced or removed.
//
// The temporary names are ".DIR.eugene-partial.HOST.PID.TOKEN" (the run's
// staging folder, its marker repeating "staging TOKEN") and
// ".DIR.eugene-old.HOST.PID.TOKEN" (the previous output, between the two
// renames of a commit).

#include <filesystem>
#include <string>

#include "core/error.h"

namespace eugene::core {

// The marker's name inside an output folder.
inline constexpr const char* kOutputMarker = ".eugene-output";

class OutputFolder {
 public:
  // Before any work. Also tidies what killed runs of this host left beside
  // DIR: a staging folder whose process is gone and whose marker carries its
  // token is removed; a replaced output whose process is gone and which
  // holds only what its marker lists is renamed back when DIR is missing,
  // removed otherwise. kUsage for an empty name or the file system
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
  std::string token_;             // names this run's temporary folders
};

}  // namespace eugene::core
