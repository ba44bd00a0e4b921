#include "core/output_folder.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <optional>
#include <set>
#include <system_error>
#include <vector>

#include <signal.h>
#include <unistd.h>

#include "core/files.h"

namespace eugene::core {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxMarkerBytes = std::size_t{1} << 20;
constexpr const char* kMarkerHeader =
    "eugene output folder: a run of eugene wrote every entry listed below\n";

// The entries a folder's marker lists, or an empty set when it has none.
std::set<std::string> marked_entries(const fs::path& dir, bool& has_marker) {
  std::set<std::string> names;
  auto text = read_file(dir / kOutputMarker, kMaxMarkerBytes);
  has_marker = text.has_value();
  if (!text) return names;
  std::size_t start = text->find('\n');  // the first line says what the file is
  while (start != std::string::npos && start + 1 < text->size()) {
    const std::size_t end = text->find('\n', start + 1);
    names.insert(text->substr(start + 1, end == std::string::npos ? end : end - start - 1));
    start = end;
  }
  return names;
}

// Why `dir` may not be replaced, or empty when it may.
std::string refusal(const fs::path& dir) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(dir, ec);
  if (status.type() == fs::file_type::not_found) return {};
  if (ec) return "cannot check the output folder: " + ec.message();
  if (status.type() == fs::file_type::symlink) return "is a symbolic link: refusing to replace it";
  if (status.type() != fs::file_type::directory)
    return "is not a folder (a file, device or pipe): refusing to replace it by the output folder";
  bool has_marker = false;
  const std::set<std::string> ours = marked_entries(dir, has_marker);
  std::vector<std::string> foreign;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name == kOutputMarker || ours.contains(name)) continue;
    foreign.push_back(name);
  }
  if (ec) return "cannot list the output folder: " + ec.message();
  if (foreign.empty()) return {};
  std::string listed = "'" + foreign.front() + "'";
  if (foreign.size() > 1) listed += " and " + std::to_string(foreign.size() - 1) + " more";
  return std::string(has_marker ? "holds files no run of Eugene's wrote ("
                                : "is not an Eugene output folder (") +
         listed + "): refusing to replace it; choose another -o or empty it";
}

bool process_gone(long pid) { return pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH; }

std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "host";
  std::string host(name);
  for (char& c : host)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '_';
  return host.empty() ? "host" : host;
}

// A leftover's name: ".NAME.eugene-KIND.HOST.PID.TOKEN". Hidden, on this
// host only (a PID means nothing on another machine sharing the folder),
// and carrying a token its marker repeats, so that a folder is taken for a
// leftover only when a run of Eugene's made it.
struct Leftover {
  long pid = -1;
  std::string token;
};

std::string leftover_prefix(const std::string& name, const char* kind) {
  return "." + name + ".eugene-" + kind + "." + host_name() + ".";
}

std::optional<Leftover> parse_leftover(const std::string& entry, const std::string& prefix) {
  if (!entry.starts_with(prefix)) return std::nullopt;
  const std::string rest = entry.substr(prefix.size());
  const std::size_t dot = rest.find('.');
  if (dot == std::string::npos) return std::nullopt;
  Leftover leftover;
  const auto [end, error] = std::from_chars(rest.data(), rest.data() + dot, leftover.pid);
  if (error != std::errc{} || end != rest.data() + dot) return std::nullopt;
  leftover.token = rest.substr(dot + 1);
  if (leftover.token.size() != 16) return std::nullopt;
  return leftover;
}

// A staging folder of a killed run: its marker names it by its token.
bool is_our_staging(const fs::path& dir, const std::string& token) {
  std::error_code ec;
  if (fs::symlink_status(dir, ec).type() != fs::file_type::directory) return false;
  auto marker = read_file(dir / kOutputMarker, kMaxMarkerBytes);
  return marker && marker->find("\nstaging " + token + "\n") != std::string::npos;
}

void tidy_leftovers(const fs::path& dir) {
  const fs::path parent = dir.parent_path();
  const std::string name = dir.filename().string();
  const std::string partial_prefix = leftover_prefix(name, "partial"),
                    old_prefix = leftover_prefix(name, "old");
  std::vector<std::pair<fs::path, Leftover>> partial, old;
  std::error_code ec;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string entry = it->path().filename().string();
    if (const auto l = parse_leftover(entry, partial_prefix); l && process_gone(l->pid))
      partial.emplace_back(it->path(), *l);
    if (const auto l = parse_leftover(entry, old_prefix); l && process_gone(l->pid))
      old.emplace_back(it->path(), *l);
  }
  for (const auto& [path, leftover] : partial)
    if (is_our_staging(path, leftover.token)) fs::remove_all(path, ec);
  // The newest replaced output first (by name: a deterministic order).
  std::sort(old.begin(), old.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& [path, leftover] : old) {
    // A replaced output holds only what its marker lists; anything else
    // makes it someone's, and it stays where it is.
    if (fs::symlink_status(path, ec).type() != fs::file_type::directory || !refusal(path).empty()) continue;
    // A kill between the two renames left DIR absent: the last run's output comes back.
    if (fs::symlink_status(dir, ec).type() == fs::file_type::not_found) {
      fs::rename(path, dir, ec);
      if (!ec) continue;
    }
    fs::remove_all(path, ec);
  }
}

}  // namespace

OutputFolder::OutputFolder(fs::path dir, std::string display)
    : dir_(std::move(dir)), display_(std::move(display)) {}

OutputFolder::OutputFolder(OutputFolder&& other) noexcept
    : dir_(std::move(other.dir_)),
      display_(std::move(other.display_)),
      staged_(std::move(other.staged_)),
      token_(std::move(other.token_)) {
  other.staged_.clear();
}

OutputFolder::~OutputFolder() {
  if (staged_.empty()) return;
  std::error_code ec;
  fs::remove_all(staged_, ec);
}

Result<OutputFolder> OutputFolder::claim(const fs::path& dir) {
  const std::string display = dir.string();
  if (display.empty()) return fail(ErrorCode::kUsage, "the output folder name is empty");
  std::error_code ec;
  fs::path absolute = fs::absolute(dir, ec).lexically_normal();
  if (ec) return fail(ErrorCode::kCannotWrite, "cannot resolve the output folder: " + ec.message(), display);
  if (!absolute.has_filename()) absolute = absolute.parent_path();  // "out/" is "out"
  if (!absolute.has_filename() || absolute == absolute.root_path())
    return fail(ErrorCode::kUsage, "is the file system root: choose a folder to write into", display);
  fs::create_directories(absolute.parent_path(), ec);
  if (ec) return fail(ErrorCode::kCannotWrite, "cannot create the parent folder: " + ec.message(), display);
  tidy_leftovers(absolute);
  if (std::string why = refusal(absolute); !why.empty()) return fail(ErrorCode::kCannotWrite, why, display);
  return OutputFolder(std::move(absolute), display);
}

Result<fs::path> OutputFolder::stage() {
  if (!staged_.empty()) return staged_;
  token_ = random_token();
  const fs::path staged = dir_.parent_path() / (leftover_prefix(dir_.filename().string(), "partial") +
                                                std::to_string(::getpid()) + "." + token_);
  std::error_code ec;
  if (!fs::create_directory(staged, ec))
    return fail(ErrorCode::kCannotWrite, "cannot create the output folder: " + ec.message(), staged.string());
  staged_ = staged;
  // Marked at once, so that a run killed while writing leaves a folder the
  // next run knows as ours; commit() lists the entries.
  if (auto marked =
          write_file_atomic(staged_ / kOutputMarker, std::string(kMarkerHeader) + "staging " + token_ + "\n");
      !marked)
    return std::unexpected(marked.error());
  return staged_;
}

Result<void> OutputFolder::commit() {
  if (staged_.empty()) return fail(ErrorCode::kInternal, "output folder committed before it was staged");
  std::string marker = kMarkerHeader;
  std::error_code ec;
  std::vector<std::string> names;
  for (fs::directory_iterator it(staged_, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().filename() != kOutputMarker) names.push_back(it->path().filename().string());
  std::sort(names.begin(), names.end());
  for (const std::string& name : names) marker += name + "\n";
  if (auto written = write_file_atomic(staged_ / kOutputMarker, marker); !written) return written;
  if (std::string why = refusal(dir_); !why.empty()) return fail(ErrorCode::kCannotWrite, why, display_);

  const fs::path old = dir_.parent_path() / (leftover_prefix(dir_.filename().string(), "old") +
                                             std::to_string(::getpid()) + "." + token_);
  const bool had = fs::symlink_status(dir_, ec).type() != fs::file_type::not_found;
  ec.clear();
  if (had) fs::rename(dir_, old, ec);
  if (!ec) fs::rename(staged_, dir_, ec);
  if (ec) {
    std::error_code ignored;
    if (had && !fs::exists(dir_, ignored)) fs::rename(old, dir_, ignored);
    return fail(ErrorCode::kCannotWrite, "cannot move the outputs into place: " + ec.message(), display_);
  }
  staged_.clear();
  if (had) fs::remove_all(old, ec);
  return {};
}

}  // namespace eugene::core
