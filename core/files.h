#pragma once
// File access with the error rules of DESIGN §3: reads are size-capped before
// allocating; writes go to a temporary name in the same folder and are renamed
// into place, so a failed run never leaves a partial file.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "core/error.h"

namespace eugene::core {

// Whole file as bytes; kMissingInput when absent or unreadable, kBadInput when
// larger than max_bytes.
Result<std::string> read_file(const std::filesystem::path& path, std::size_t max_bytes);

// Writes `content` atomically (temp + rename); kCannotWrite on failure.
Result<void> write_file_atomic(const std::filesystem::path& path, std::string_view content);

}  // namespace eugene::core
