#include "core/isolated.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <new>
#include <string_view>

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define EUGENE_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define EUGENE_ASAN 1
#endif

namespace eugene::core {
namespace {

// The reply's first byte: the work's result or its error.
constexpr char kOk = 'O', kFailed = 'E';

bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

std::string encode(const Result<std::string>& result) {
  if (result) return kOk + *result;
  const Error& e = result.error();
  const auto code = static_cast<std::int32_t>(e.code);
  const auto line = static_cast<std::int32_t>(e.line);
  const auto file_size = static_cast<std::uint32_t>(e.file.size());
  char head[13] = {kFailed};
  std::memcpy(head + 1, &code, 4);
  std::memcpy(head + 5, &line, 4);
  std::memcpy(head + 9, &file_size, 4);
  return std::string(head, sizeof head) + e.file + e.message;
}

Result<std::string> decode(std::string_view bytes, const std::string& what) {
  if (bytes.starts_with(kOk)) return std::string(bytes.substr(1));
  constexpr std::size_t kHead = 1 + 4 + 4 + 4;
  if (bytes.size() < kHead || !bytes.starts_with(kFailed))
    return fail(ErrorCode::kBadInput, "the isolated reader ended without a result", what);
  std::int32_t code = 0, line = 0;
  std::uint32_t file_size = 0;
  std::memcpy(&code, bytes.data() + 1, 4);
  std::memcpy(&line, bytes.data() + 5, 4);
  std::memcpy(&file_size, bytes.data() + 9, 4);
  if (file_size > bytes.size() - kHead)
    return fail(ErrorCode::kInternal, "garbled reply from the isolated reader");
  // Only the codes the CLI documents reach its exit status, whatever the child wrote.
  switch (static_cast<ErrorCode>(code)) {
    case ErrorCode::kJobsFailed:
    case ErrorCode::kUsage:
    case ErrorCode::kBadInput:
    case ErrorCode::kMissingInput:
    case ErrorCode::kInternal:
    case ErrorCode::kCannotWrite:
      break;
    default:
      code = static_cast<std::int32_t>(ErrorCode::kInternal);
  }
  return std::unexpected(Error{static_cast<ErrorCode>(code), std::string(bytes.substr(kHead + file_size)),
                               std::string(bytes.substr(kHead, file_size)), line});
}

#ifndef EUGENE_ASAN
// The child's virtual memory now [bytes], from /proc/self/statm (pages).
std::size_t current_address_space() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0;
  statm >> pages;
  return pages * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}
#endif

[[noreturn]] void child(int fd, pid_t parent, const std::function<Result<std::string>()>& work,
                        const IsolationLimits& limits) {
  // A parent killed while the child parses must not leave it running on.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(1);
  const rlimit no_core{0, 0};
  ::setrlimit(RLIMIT_CORE, &no_core);
  // CPU time as a second bound beside the parent's wall clock, in case the parent stalls.
  const auto cpu_seconds = static_cast<rlim_t>(limits.max_seconds) + 2;
  const rlimit cpu{cpu_seconds, cpu_seconds + 1};  // SIGXCPU first, SIGKILL a second on
  ::setrlimit(RLIMIT_CPU, &cpu);
#ifndef EUGENE_ASAN
  const rlim_t memory = current_address_space() + limits.max_extra_memory;
  const rlimit address_space{memory, memory};
  ::setrlimit(RLIMIT_AS, &address_space);
#else
  (void)limits;
#endif
  Result<std::string> result = fail(ErrorCode::kInternal, "no result");
  try {
    result = work();
  } catch (const std::bad_alloc&) {
    result = fail(ErrorCode::kBadInput, "ran out of its memory limit");
  } catch (const std::exception& e) {
    result = fail(ErrorCode::kBadInput, e.what());
  } catch (...) {
    result = fail(ErrorCode::kBadInput, "failed with an unknown exception");
  }
  const std::string reply = encode(result);
  ::_exit(write_all(fd, reply.data(), reply.size()) ? 0 : 1);
}

std::string signal_name(int signal) {
  const char* name = ::sigabbrev_np(signal);
  return name != nullptr ? std::string("SIG") + name : "signal " + std::to_string(signal);
}

}  // namespace

Result<std::string> run_isolated(const std::function<Result<std::string>()>& work, const std::string& what,
                                 const IsolationLimits& limits) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    return fail(ErrorCode::kInternal, std::string("cannot create a pipe: ") + std::strerror(errno));
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return fail(ErrorCode::kInternal, std::string("cannot fork: ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    child(fds[1], parent, work, limits);
  }
  ::close(fds[1]);

  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(limits.max_seconds));
  std::string reply;
  std::string overrun;
  char buffer[1 << 16];
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) {
      char text[64];
      std::snprintf(text, sizeof text, "took longer than %g s", limits.max_seconds);
      overrun = text;
      break;
    }
    pollfd pending{fds[0], POLLIN, 0};
    const int ready = ::poll(&pending, 1, static_cast<int>(std::min<long long>(left, 1000)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    reply.append(buffer, static_cast<std::size_t>(n));
    if (reply.size() > limits.max_result_bytes + 64) {
      overrun = "sent back more than " + std::to_string(limits.max_result_bytes) + " bytes";
      break;
    }
  }
  ::close(fds[0]);
  if (!overrun.empty()) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!overrun.empty()) return fail(ErrorCode::kBadInput, overrun, what);
  if (WIFSIGNALED(status)) {
    const int signal = WTERMSIG(status);
    if (signal == SIGXCPU) return fail(ErrorCode::kBadInput, "used more than its CPU time limit", what);
    return fail(ErrorCode::kBadInput, "crashed (" + signal_name(signal) + ")", what);
  }
  // A sanitizer turns a crash into its report and exit status 1; a reply is
  // trusted only from a child that finished writing it.
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return fail(ErrorCode::kBadInput, "crashed (exit status " + std::to_string(WEXITSTATUS(status)) + ")",
                what);
  auto result = decode(reply, what);
  if (!result && result.error().file.empty()) result.error().file = what;
  return result;
}

}  // namespace eugene::core
