#include "exporters/fbx_export.h"

#include "core/data_dir.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace eugene::exporters {
namespace {

namespace fs = std::filesystem;
using core::ErrorCode;
using core::fail;

// Found at run time, beside the installed or built executable (core/data_dir.h).
fs::path script() { return core::data_dir() / "blender" / "glb_to_fbx.py"; }
constexpr std::string_view kDoneMarker = "glb_to_fbx: frames ";
constexpr std::string_view kFbxMagic = "Kaydara FBX Binary";
// Blender prints a few lines per object; the tail is where its errors are.
constexpr std::size_t kKeptOutput = 64 * 1024;

std::optional<fs::path> find_blender() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::istringstream folders(path);
  std::string folder;
  while (std::getline(folders, folder, ':')) {
    if (folder.empty()) continue;
    const fs::path candidate = fs::path(folder) / "blender";
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return std::nullopt;
}

struct Finished {
  int status = -1;     // exit status, or -1 when killed by a signal
  std::string output;  // stdout and stderr interleaved, the last kKeptOutput bytes
};

// Runs `program` with `args` and this process's environment plus `extra_env`
// ("NAME=value", replacing NAME), stdin from /dev/null, and waits for it.
core::Result<Finished> run(const fs::path& program, const std::vector<std::string>& args,
                           const std::vector<std::string>& extra_env) {
  std::array<int, 2> pipe_fds{};
  if (::pipe2(pipe_fds.data(), O_CLOEXEC) != 0)
    return fail(ErrorCode::kInternal, std::string("cannot create a pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], 1);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], 2);
  std::vector<std::string> argv_storage{program.string()};
  argv_storage.insert(argv_storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_storage = extra_env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string_view entry(*e);
    const bool replaced = std::any_of(extra_env.begin(), extra_env.end(), [&](const std::string& x) {
      return entry.substr(0, entry.find('=') + 1) == x.substr(0, x.find('=') + 1);
    });
    if (!replaced) env_storage.emplace_back(entry);
  }
  std::vector<char*> envp;
  for (std::string& e : env_storage) envp.push_back(e.data());
  envp.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fds[1]);
  if (spawned != 0) {
    ::close(pipe_fds[0]);
    return fail(ErrorCode::kInternal, "cannot start " + program.string() + ": " + std::strerror(spawned));
  }
  Finished finished;
  std::array<char, 8192> buffer{};
  for (;;) {
    const ssize_t n = ::read(pipe_fds[0], buffer.data(), buffer.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    finished.output.append(buffer.data(), static_cast<std::size_t>(n));
    if (finished.output.size() > 2 * kKeptOutput)
      finished.output.erase(0, finished.output.size() - kKeptOutput);
  }
  ::close(pipe_fds[0]);
  int wait_status = 0;
  while (::waitpid(pid, &wait_status, 0) < 0)
    if (errno != EINTR)
      return fail(ErrorCode::kInternal, std::string("cannot wait for Blender: ") + std::strerror(errno));
  finished.status = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1;
  return finished;
}

// The line of Blender's output that says what went wrong: the last Python
// exception ("RuntimeError: Error: Bad glTF: ..."), else the last line naming
// an error other than Blender's closing "Error: script failed", else the
// last non-empty one.
std::string blender_complaint(const std::string& output) {
  static const std::regex exception(R"(^\w+(Error|Exception): .*)");
  std::istringstream lines(output);
  std::string line, last, last_error, last_exception;
  while (std::getline(lines, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    last = line;
    if (std::regex_match(line, exception)) last_exception = line;
    if (line.find("rror") != std::string::npos && !line.starts_with("Error: script failed"))
      last_error = line;
  }
  return !last_exception.empty() ? last_exception : !last_error.empty() ? last_error : last;
}

// The shortest decimal that reads back as `value`, for the script's argument.
std::string exact_decimal(double value) {
  std::array<char, 32> text{};
  const auto end = std::to_chars(text.data(), text.data() + text.size(), value).ptr;
  return std::string(text.data(), end);
}

}  // namespace

std::string fbx_export_missing() {
#ifndef EUGENE_WITH_FBX
  return "this eugene was built without FBX export (EUGENE_WITH_FBX=OFF): choose --format glb";
#endif
  if (!find_blender())
    return "FBX export needs Blender (Debian package blender): install it or choose --format glb";
  std::error_code ec;
  if (!fs::is_regular_file(script(), ec))
    return "FBX export needs its Blender script: " + script().string() + " is missing";
  return {};
}

bool fbx_export_available() {
  std::error_code ec;
#ifdef EUGENE_WITH_FBX
  return find_blender().has_value() && fs::is_regular_file(script(), ec);
#else
  (void)ec;
  return false;  // built without FBX export
#endif
}

core::Result<void> write_fbx(const fs::path& glb, const fs::path& out_fbx, double fps) {
  const std::optional<fs::path> blender = find_blender();
  if (!blender) {
    return fail(ErrorCode::kUsage,
                "FBX export needs Blender (Debian package blender): install it or choose --format glb",
                out_fbx.string());
  }
  std::error_code ec;
  if (!fs::is_regular_file(script(), ec))
    return fail(ErrorCode::kInternal, "the Blender script is missing: " + script().string(),
                out_fbx.string());
  if (!(std::isfinite(fps) && fps > 0.0))
    return fail(ErrorCode::kInternal, "fps must be positive, got " + exact_decimal(fps), out_fbx.string());
  if (!fs::is_regular_file(glb, ec)) return fail(ErrorCode::kMissingInput, "no such GLB file", glb.string());

  const fs::path dir = out_fbx.has_parent_path() ? out_fbx.parent_path() : fs::path(".");
  fs::create_directories(dir, ec);
  if (ec) return fail(ErrorCode::kCannotWrite, "cannot create folder: " + ec.message(), out_fbx.string());
  // Created here, not by Blender, so an unwritable folder is reported as such;
  // the pid keeps concurrent jobs writing into one folder apart. Blender's
  // exporter wants the .fbx extension.
  const fs::path temp =
      dir / ("." + out_fbx.filename().string() + ".tmp" + std::to_string(::getpid()) + ".fbx");
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    return fail(ErrorCode::kCannotWrite, std::string("cannot create temporary file: ") + std::strerror(errno),
                out_fbx.string());
  ::close(fd);
  const auto discard = [&temp](core::Error error) -> core::Result<void> {
    std::error_code ignored;
    fs::remove(temp, ignored);
    return std::unexpected(std::move(error));
  };

  // Blender's FBX object ids are Python string hashes: a fixed seed makes
  // equal scenes give equal bytes.
  const auto finished =
      run(*blender,
          {"-b", "--factory-startup", "--python-exit-code", "1", "--python", script().string(), "--",
           fs::absolute(glb).string(), fs::absolute(temp).string(), exact_decimal(fps)},
          {"PYTHONHASHSEED=0"});
  if (!finished) return discard(finished.error());
  if (finished->status != 0 || finished->output.find(kDoneMarker) == std::string::npos) {
    return discard({ErrorCode::kInternal,
                    "Blender could not convert " + glb.string() + " to FBX (exit status " +
                        std::to_string(finished->status) + "): " + blender_complaint(finished->output),
                    out_fbx.string()});
  }
  std::array<char, kFbxMagic.size()> magic{};
  const int check = ::open(temp.c_str(), O_RDONLY | O_CLOEXEC);
  const ssize_t got = check < 0 ? -1 : ::read(check, magic.data(), magic.size());
  if (check >= 0) ::close(check);
  if (got != static_cast<ssize_t>(magic.size()) || std::string_view(magic.data(), magic.size()) != kFbxMagic)
    return discard(
        {ErrorCode::kInternal, "Blender reported success but wrote no binary FBX", out_fbx.string()});

  fs::rename(temp, out_fbx, ec);
  if (ec)
    return discard({ErrorCode::kCannotWrite, "cannot rename into place: " + ec.message(), out_fbx.string()});
  return {};
}

}  // namespace eugene::exporters
