#include "core/files.h"

#include <cstdio>
#include <fstream>
#include <optional>
#include <system_error>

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

Result<void> write_file_atomic(const fs::path& path, std::string_view content) {
  if (auto usable = check_output_file(path); !usable) return usable;
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return fail(ErrorCode::kCannotWrite, "cannot create folder: " + ec.message(), path.string());
  // The pid keeps concurrent jobs writing into one folder apart.
  const fs::path temp = dir / ("." + path.filename().string() + ".tmp" + std::to_string(::getpid()));
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) return fail(ErrorCode::kCannotWrite, "cannot create temporary file", path.string());
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      fs::remove(temp, ec);
      return fail(ErrorCode::kCannotWrite, "write failed", path.string());
    }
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
