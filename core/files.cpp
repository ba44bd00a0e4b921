#include "core/files.h"

#include <cstdio>
#include <fstream>
#include <system_error>

#include <unistd.h>

namespace eugene::core {

namespace fs = std::filesystem;

Result<std::string> read_file(const fs::path& path, std::size_t max_bytes) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) return fail(ErrorCode::kMissingInput, "no such file", path.string());
  if (fs::is_directory(status))
    return fail(ErrorCode::kMissingInput, "is a directory, not a file", path.string());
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

Result<void> write_file_atomic(const fs::path& path, std::string_view content) {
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
