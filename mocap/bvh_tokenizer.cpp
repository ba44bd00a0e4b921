#include "mocap/bvh_tokenizer.h"

#include <array>
#include <cstdio>

namespace eugene::mocap::bvh_format {

namespace {

enum class ByteClass : unsigned char { kText, kBlank, kLineFeed, kCarriageReturn, kBrace, kBinary };

constexpr std::array<ByteClass, 256> make_byte_classes() {
  std::array<ByteClass, 256> classes{};
  for (int b = 0; b < 256; ++b) {
    ByteClass c = ByteClass::kText;  // bytes >= 0x80 too: joint names may be UTF-8
    if (b < 0x20 || b == 0x7f) c = ByteClass::kBinary;
    if (b == ' ' || b == '\t' || b == '\v' || b == '\f') c = ByteClass::kBlank;
    if (b == '\n') c = ByteClass::kLineFeed;
    if (b == '\r') c = ByteClass::kCarriageReturn;
    if (b == '{' || b == '}') c = ByteClass::kBrace;
    classes[static_cast<std::size_t>(b)] = c;
  }
  return classes;
}

constexpr std::array<ByteClass, 256> kByteClasses = make_byte_classes();

ByteClass classify(char c) { return kByteClasses[static_cast<unsigned char>(c)]; }

}  // namespace

Tokenizer::Tokenizer(std::string_view text, std::string file, std::size_t max_line_bytes)
    : text_(text), file_(std::move(file)), max_line_bytes_(max_line_bytes) {
  if (text_.starts_with("\xEF\xBB\xBF")) pos_ = line_start_ = 3;
}

core::Error Tokenizer::error(int line, std::string message) const {
  return core::Error{core::ErrorCode::kBadInput, std::move(message), file_, line};
}

core::Result<Token> Tokenizer::peek() {
  if (!peeked_) {
    auto token = scan();
    if (!token) return token;
    peeked_ = *token;
  }
  return *peeked_;
}

core::Result<Token> Tokenizer::next() {
  if (peeked_) {
    const Token token = *peeked_;
    peeked_.reset();
    last_line_ = token.at_end() ? last_line_ : token.line;
    return token;
  }
  auto token = scan();
  if (token && !token->at_end()) last_line_ = token->line;
  return token;
}

core::Result<Token> Tokenizer::scan() {
  const auto too_long = [&] {
    return std::unexpected(
        error(line_, "line is longer than the limit of " + std::to_string(max_line_bytes_) + " bytes"));
  };
  const auto binary = [&](char c) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02x", static_cast<unsigned char>(c));
    return std::unexpected(error(line_, std::string("binary data: byte ") + hex + " is not BVH text"));
  };
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    switch (classify(c)) {
      case ByteClass::kLineFeed:
        ++pos_;
        ++line_;
        line_start_ = pos_;
        continue;
      case ByteClass::kCarriageReturn:
        ++pos_;
        if (pos_ < text_.size() && text_[pos_] == '\n') ++pos_;
        ++line_;
        line_start_ = pos_;
        continue;
      case ByteClass::kBlank:
        ++pos_;
        if (pos_ - line_start_ > max_line_bytes_) return too_long();
        continue;
      case ByteClass::kBinary:
        return binary(c);
      case ByteClass::kBrace:
        ++pos_;
        return Token{text_.substr(pos_ - 1, 1), line_};
      case ByteClass::kText: {
        const std::size_t begin = pos_;
        while (pos_ < text_.size() && classify(text_[pos_]) == ByteClass::kText) ++pos_;
        if (pos_ - line_start_ > max_line_bytes_) return too_long();
        if (pos_ < text_.size() && classify(text_[pos_]) == ByteClass::kBinary) return binary(text_[pos_]);
        return Token{text_.substr(begin, pos_ - begin), line_};
      }
    }
  }
  return Token{{}, last_line_};
}

}  // namespace eugene::mocap::bvh_format
