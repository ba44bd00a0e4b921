#pragma once
// File access with the error rules of DESIGN §3: reads are size-capped before
// allocating; writes go to a temporary name in the same folder and are renamed
// into place, so a failed run never leaves a partial file, and they never
// replace anything but a regular file, so a careless -o cannot destroy a
// folder, a device or a link.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "core/error.h"

namespace eugene::core {

// Whole file as bytes; kMissingInput when absent or unreadable, kBadInput when
// larger than max_bytes.
Result<std::string> read_file(const std::filesystem::path& path, std::size_t max_bytes);

// The first max_bytes + 1 bytes at most (the whole file when shorter), with
// read_file's other errors: a caller that gets more than max_bytes knows the
// file is too long and can say on which line the limit falls.
Result<std::string> read_file_head(const std::filesystem::path& path, std::size_t max_bytes);

// Whether an output file may be written at `path`, for commands to ask before
// any work. kUsage for an empty name or one ending in '/' (a folder, not a
// file); kCannotWrite when something other than a regular file is there (a
// folder, a device, a pipe, a socket, a symbolic link): replacing it would
// destroy it.
Result<void> check_output_file(const std::filesystem::path& path);

// kUsage when `output` and `input` name the same existing file: the output
// would destroy what it is made from. `what` names the input in the message.
Result<void> check_not_input(const std::filesystem::path& output, const std::filesystem::path& input,
                             std::string_view what);

// A 16-hex-digit token from the system's entropy source, for names no other
// run can pick. Never in outputs: they must stay deterministic.
std::string random_token();

// Creates a new empty hidden file in `folder` named ".STEM.eugene-tmp.TOKEN
// SUFFIX", refusing to follow or reuse anything already there (O_EXCL,
// O_NOFOLLOW); returns its path. kCannotWrite on failure.
Result<std::filesystem::path> create_temporary(const std::filesystem::path& folder, std::string_view stem,
                                               std::string_view suffix);

// Writes `content` atomically (temp + rename) after check_output_file;
// kCannotWrite on failure.
Result<void> write_file_atomic(const std::filesystem::path& path, std::string_view content);

}  // namespace eugene::core
