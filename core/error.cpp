#include "core/error.h"

namespace eugene::core {

std::string Error::what() const {
  if (file.empty()) return message;
  if (line > 0) return file + ":" + std::to_string(line) + ": " + message;
  return file + ": " + message;
}

}  // namespace eugene::core
