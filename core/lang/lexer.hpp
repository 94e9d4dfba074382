// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/lexer.hpp: splits a Math-c text into tokens on demand, so that parse_expression_at never reads
// past the expression it parses. Comments (`//`, `%`, `#` to the end of the line) and blanks are skipped;
// newlines are tokens.
#pragma once

#include "core/lang/source.hpp"
#include "core/lang/token.hpp"

#include <cstddef>
#include <string_view>

namespace mathc::lang {

class lexer {
 public:
  /// Reads `text` from byte `offset` on.
  explicit lexer(std::string_view text, std::size_t offset = 0) : text_(text), pos_(offset) {}

  /// The next token; after the end, `end` again. Never throws: a character that starts no token is an
  /// `invalid` token one code point long, and a malformed number (`2x`, `1e`) an `invalid` token covering it,
  /// so that only a parser that needs the token reports it.
  token next();

  std::string_view text() const { return text_; }

 private:
  /// Skips blanks and comments, not newlines; true if anything was skipped.
  bool skip_blanks();
  void lex_number(token& t);
  /// True if an identifier may contain the character at `at` (an ASCII letter, `_`, a digit if `digits`, or
  /// a multi-byte UTF-8 character other than `°`).
  bool is_identifier_char(std::size_t at, bool digits) const;
  /// Bytes in the UTF-8 character at `at` (1 for a stray continuation byte).
  std::size_t char_length(std::size_t at) const;

  std::string_view text_;
  std::size_t pos_;
};

/// True if the bytes at `at` are `°` (U+00B0, C2 B0).
bool is_degree_sign(std::string_view text, std::size_t at);

}  // namespace mathc::lang
