// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/token.hpp: the tokens of Math-c, each with its span and whether whitespace precedes it (inside
// brackets `[4 -6i]` is two elements and `[4 - 6i]` one, so the parser needs to know).
#pragma once

#include "core/lang/source.hpp"

#include <string>
#include <string_view>

namespace mathc::lang {

enum class token_kind {
  end,          ///< end of input
  newline,      ///< `\n`: separates statements, and rows inside `[ ]`
  number,       ///< `0.866025`, `1e-3`, `.5`, `2.`
  imaginary,    ///< `4i`, `1j`, `2.5e3i`
  identifier,   ///< `θ`, `x0`, `qinv`
  plus,         ///< `+`
  minus,        ///< `-`
  star,         ///< `*`
  slash,        ///< `/`
  caret,        ///< `^`
  degree,       ///< `°`
  apostrophe,   ///< `'`
  concat,       ///< `<->`
  equal_equal,  ///< `==`
  assign,       ///< `=`
  lparen,       ///< `(`
  rparen,       ///< `)`
  lbracket,     ///< `[`
  rbracket,     ///< `]`
  comma,        ///< `,`
  semicolon,    ///< `;`
  colon,        ///< `:`
  invalid,      ///< no token: `$`, `2x`; the parser reports `problem` when it reaches it
};

struct token {
  token_kind kind = token_kind::end;
  source_span span;
  bool space_before = false;  ///< whitespace, a comment or a newline comes right before it
  bool space_after = false;   ///< whitespace, a comment or a newline comes right after it
  double value = 0;           ///< of a number or imaginary literal
  const char* problem = "";   ///< of an invalid token: "unexpected character", "invalid number", ...
};

/// How a message names the token: `'=='`, `'given'`, `end of input`, `end of line`.
std::string describe(const token& t, std::string_view text);

}  // namespace mathc::lang
