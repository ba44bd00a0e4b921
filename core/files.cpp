#include "core/files.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <random>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace eugene::core {

namespace fs = std::filesystem;

namespace {

// Why `path` cannot be read as a file, or nothing.
std::optional<Error> unreadable(const fs::path& path) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    return Error{ErrorCode::kMissingInput, "cannot read: " + ec.message(), path.string(), 0};
  if (!fs::exists(status)) return Error{ErrorCode::kMissingInput, "no such file", path.string(), 0};
  if (fs::is_directory(status))
    return Error{ErrorCode::kMissingInput, "is a directory, not a file", path.string(), 0};
  if (!fs::is_regular_file(status))
    return Error{ErrorCode::kMissingInput, "is not a regular file (a device, pipe or socket)", path.string(),
                 0};
  return std::nullopt;
}

}  // namespace

Result<std::string> read_file_head(const fs::path& path, std::size_t max_bytes) {
  if (auto why = unreadable(path)) return std::unexpected(*why);
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(ErrorCode::kMissingInput, "cannot open for reading", path.string());
  std::string bytes(max_bytes + 1, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  return bytes;
}

Result<std::string> read_file(const fs::path& path, std::size_t max_bytes) {
  if (auto why = unreadable(path)) return std::unexpected(*why);
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) return fail(ErrorCode::kMissingInput, "cannot read: " + ec.message(), path.string());
  if (size > max_bytes) {
    return fail(ErrorCode::kBadInput,
                "file is " + std::to_string(size) + " bytes, over the limit of " + std::to_string(max_bytes),
                path.string());
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(ErrorCode::kMissingInput, "cannot open for reading", path.string());
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (in.gcount() != static_cast<std::streamsize>(size)) {
    return fail(ErrorCode::kMissingInput, "short read", path.string());
  }
  return bytes;
}

Result<void> check_output_file(const fs::path& path) {
  const std::string name = path.string();
  if (name.empty()) return fail(ErrorCode::kUsage, "an output file name is empty");
  if (name.back() == '/')
    return fail(ErrorCode::kUsage, "names a folder (ends in '/'), an output file is expected", name);
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    return fail(ErrorCode::kCannotWrite, "cannot check the output: " + ec.message(), name);
  switch (status.type()) {
    case fs::file_type::not_found:
    case fs::file_type::regular:
      return {};
    case fs::file_type::directory:
      return fail(ErrorCode::kCannotWrite, "is a folder: refusing to replace it by a file", name);
    case fs::file_type::symlink:
      return fail(ErrorCode::kCannotWrite, "is a symbolic link: refusing to replace it; name its target",
                  name);
    default:
      return fail(ErrorCode::kCannotWrite,
                  "is not a regular file (a device, pipe or socket): refusing to replace it", name);
  }
}

Result<void> check_not_input(const fs::path& output, const fs::path& input, std::string_view what) {
  std::error_code ec;
  if (fs::equivalent(output, input, ec) && !ec) {
    return fail(ErrorCode::kUsage, "is the " + std::string(what) + ": writing it would destroy the input",
                output.string());
  }
  return {};
}

std::string random_token() {
  std::random_device device;
  char text[17];
  std::snprintf(text, sizeof text, "%08x%08x", device(), device());
  return text;
}

namespace {

// Opens a new file exclusively; the descriptor, or -1 with errno set.
int create_exclusive(const fs::path& path) {
  return ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
}

bool write_all(int fd, std::string_view content) {
  while (!content.empty()) {
    const ssize_t n = ::write(fd, content.data(), content.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    content.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

Result<std::pair<fs::path, int>> open_temporary(const fs::path& folder, std::string_view stem,
                                                std::string_view suffix) {
  for (int attempt = 0; attempt < 8; ++attempt) {
    const fs::path path =
        folder / ("." + std::string(stem) + ".eugene-tmp." + random_token() + std::string(suffix));
    const int fd = create_exclusive(path);
    if (fd >= 0) return std::pair{path, fd};
    if (errno != EEXIST)
      return fail(ErrorCode::kCannotWrite,
                  std::string("cannot create a temporary file: ") + std::strerror(errno), path.string());
  }
  return fail(ErrorCode::kCannotWrite, "cannot find a free temporary name", folder.string());
}

}  // namespace

Result<fs::path> create_temporary(const fs::path& folder, std::string_view stem, std::string_view suffix) {
  auto created = open_temporary(folder, stem, suffix);
  if (!created) return std::unexpected(created.error());
  ::close(created->second);
  return created->first;
}

Result<void> write_file_atomic(const fs::path& path, std::string_view content) {
  if (auto usable = check_output_file(path); !usable) return usable;
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return fail(ErrorCode::kCannotWrite, "cannot create folder: " + ec.message(), path.string());
  auto created = open_temporary(dir, path.filename().string(), "");
  if (!created) return std::unexpected(created.error());
  const auto& [temp, fd] = *created;
  const bool written = write_all(fd, content);
  const bool closed = ::close(fd) == 0;
  if (!written || !closed) {
    fs::remove(temp, ec);
    return fail(ErrorCode::kCannotWrite, "write failed", path.string());
  }
  fs::rename(temp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    return fail(ErrorCode::kCannotWrite, "cannot rename into place: " + ec.message(), path.string());
  }
  return {};
}

}  // namespace eugene::core
