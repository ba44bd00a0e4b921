#pragma once
// Work that may crash, hang or allocate without bound — a third-party parser
// fed a hostile file — run in a child process, so the caller gets an error
// instead of going down with it (DESIGN §6: assimp 5.2.5 has memory bugs that
// no check from outside can rule out). The child is a fork of the caller: it
// shares nothing back but the bytes its work returns.

#include <cstddef>
#include <functional>
#include <string>

#include "core/error.h"

namespace eugene::core {

struct IsolationLimits {
  // Address space the child may add to what it inherits [bytes]. Not applied
  // under AddressSanitizer, whose shadow memory a limit would starve.
  std::size_t max_extra_memory = std::size_t{2} << 30;
  double max_seconds = 60.0;                            // wall clock, then the child is killed
  std::size_t max_result_bytes = std::size_t{1} << 30;  // what it may send back
};

// `work`'s own result, or kBadInput naming `what` when the child crashed (the
// signal), ran out of memory, overran the time or sent back too much. Call
// only while the process runs one thread (fork copies only the caller's).
Result<std::string> run_isolated(const std::function<Result<std::string>()>& work, const std::string& what,
                                 const IsolationLimits& limits = {});

}  // namespace eugene::core
