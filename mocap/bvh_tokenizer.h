#pragma once
// The BVH tokenizer (internal to mocap/). Tokens are runs of text separated by
// whitespace; '{' and '}' are tokens of their own even when glued to a word.
// Lines end at LF, CRLF or a lone CR; a UTF-8 BOM is skipped. Bytes that are
// neither text nor whitespace (NUL, other control codes) and lines over the
// limit are errors at the line where they occur.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "core/error.h"

namespace eugene::mocap::bvh_format {

struct Token {
  std::string_view text;  // empty at the end of the file
  int line = 1;           // 1-based

  bool at_end() const { return text.empty(); }
};

class Tokenizer {
 public:
  Tokenizer(std::string_view text, std::string file, std::size_t max_line_bytes);

  core::Result<Token> next();
  core::Result<Token> peek();

  // Where an "unexpected end of file" points: the line of the last token read.
  int last_line() const { return last_line_; }
  // Bytes not yet scanned, a bound on how many values can still follow.
  std::size_t remaining_bytes() const { return text_.size() - pos_; }
  const std::string& file() const { return file_; }

  core::Error error(int line, std::string message) const;

 private:
  core::Result<Token> scan();

  std::string_view text_;
  std::string file_;
  std::size_t max_line_bytes_;
  std::size_t pos_ = 0;
  std::size_t line_start_ = 0;
  int line_ = 1;
  int last_line_ = 1;
  std::optional<Token> peeked_;
};

}  // namespace eugene::mocap::bvh_format
