#pragma once
// Errors and results shared by every module (DESIGN §3).
//
// Expected outcomes (no path, target out of reach) are values in a stage's own
// result type; Error is for input that cannot be used and for failures of the
// machine (I/O, internal invariants). The CLI maps ErrorCode to exit statuses.

#include <expected>
#include <string>
#include <utility>

namespace eugene::core {

// Values are the exit statuses of the `eugene` command (sysexits.h numbering).
enum class ErrorCode : int {
  kJobsFailed = 1,     // some batch jobs failed; the run itself completed
  kUsage = 64,         // command line misuse
  kBadInput = 65,      // an input file's content is unusable
  kMissingInput = 66,  // an input file does not exist or cannot be read
  kInternal = 70,      // a bug or an unexpected library failure
  kCannotWrite = 73,   // an output cannot be created
};

struct Error {
  ErrorCode code = ErrorCode::kInternal;
  std::string message;  // the reason, one line, no trailing period needed
  std::string file;     // the user file at fault, empty when none
  int line = 0;         // 1-based line in `file`, 0 when not known

  // "file:line: message", "file: message" or "message": the one line the CLI prints.
  std::string what() const;
};

template <class T>
using Result = std::expected<T, Error>;

// A failed Result with the given fields; reads as `return fail(...)`.
inline std::unexpected<Error> fail(ErrorCode code, std::string message, std::string file = {}, int line = 0) {
  return std::unexpected(Error{code, std::move(message), std::move(file), line});
}

inline std::unexpected<Error> bad_input(std::string file, int line, std::string message) {
  return fail(ErrorCode::kBadInput, std::move(message), std::move(file), line);
}

}  // namespace eugene::core
