// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/lexer.cpp: the Math-c lexer, one character of lookahead except in numbers and `<->`.
#include "core/lang/lexer.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace mathc::lang {

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
bool is_ascii_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

/// True if a comment starts at `at`.
bool is_comment(std::string_view text, std::size_t at) {
  if (at >= text.size()) return false;
  char const c = text[at];
  return c == '%' || c == '#' || (c == '/' && at + 1 < text.size() && text[at + 1] == '/');
}

/// A token's text in a message: quoted, control characters and bytes that are not UTF-8 escaped, and cut after
/// 40 bytes so that a token of a megabyte does not fill the terminal.
std::string quoted(std::string_view text) {
  std::size_t const shown = std::min<std::size_t>(text.size(), 40);
  std::string out = "'";
  for (std::size_t k = 0; k < shown;) {
    auto const u = static_cast<unsigned char>(text[k]);
    std::size_t const n = utf8_length(text, k);
    if (n == 0 || u < 0x20 || u == 0x7F) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
      ++k;
    } else {
      out.append(text.substr(k, n));
      k += n;
    }
  }
  return out + (shown < text.size() ? "'..." : "'");
}

}  // namespace

bool is_degree_sign(std::string_view text, std::size_t at) {
  return at + 1 < text.size() && static_cast<unsigned char>(text[at]) == 0xC2 &&
         static_cast<unsigned char>(text[at + 1]) == 0xB0;
}

std::string describe(const token& t, std::string_view text) {
  switch (t.kind) {
    case token_kind::end:
      return "end of input";
    case token_kind::newline:
      return "end of line";
    default:
      break;
  }
  return quoted(text.substr(t.span.offset, t.span.length));
}

std::size_t lexer::char_length(std::size_t at) const {
  std::size_t n = 1;
  if (static_cast<unsigned char>(text_[at]) >= 0xC0)
    while (at + n < text_.size() && is_continuation(text_[at + n])) ++n;
  return n;
}

bool lexer::is_identifier_char(std::size_t at, bool digits) const {
  if (at >= text_.size()) return false;
  char const c = text_[at];
  if (is_ascii_letter(c) || (digits && is_digit(c))) return true;
  return static_cast<unsigned char>(c) >= 0x80 && utf8_length(text_, at) > 0 && !is_degree_sign(text_, at);
}

bool lexer::skip_blanks() {
  std::size_t const start = pos_;
  while (pos_ < text_.size()) {
    if (is_blank(text_[pos_])) {
      ++pos_;
    } else if (is_comment(text_, pos_)) {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    } else {
      break;
    }
  }
  return pos_ != start;
}

token lexer::next() {
  token t;
  // A token at the start of a line follows a newline, which is whitespace for the bracket rules.
  t.space_before = skip_blanks() || (pos_ > 0 && pos_ <= text_.size() && text_[pos_ - 1] == '\n');
  std::size_t const start = pos_;
  t.span = {start, 0};
  if (pos_ >= text_.size()) {
    t.kind = token_kind::end;
    t.span = {text_.size(), 0};
    return t;
  }

  auto single = [&](token_kind kind, std::size_t length) {
    t.kind = kind;
    pos_ += length;
  };
  char const c = text_[pos_];
  if (utf8_length(text_, pos_) == 0) {
    single(token_kind::invalid, 1);
    t.problem = "invalid UTF-8";
  } else if (is_digit(c) || (c == '.' && pos_ + 1 < text_.size() && is_digit(text_[pos_ + 1]))) {
    lex_number(t);
  } else if (is_identifier_char(pos_, false)) {
    t.kind = token_kind::identifier;
    while (is_identifier_char(pos_, true)) pos_ += char_length(pos_);
  } else if (is_degree_sign(text_, pos_)) {
    single(token_kind::degree, 2);
  } else {
    switch (c) {
      case '\n': single(token_kind::newline, 1); break;
      case '+': single(token_kind::plus, 1); break;
      case '-': single(token_kind::minus, 1); break;
      case '*': single(token_kind::star, 1); break;
      case '/': single(token_kind::slash, 1); break;
      case '^': single(token_kind::caret, 1); break;
      case '\'': single(token_kind::apostrophe, 1); break;
      case '(': single(token_kind::lparen, 1); break;
      case ')': single(token_kind::rparen, 1); break;
      case '[': single(token_kind::lbracket, 1); break;
      case ']': single(token_kind::rbracket, 1); break;
      case ',': single(token_kind::comma, 1); break;
      case ';': single(token_kind::semicolon, 1); break;
      case ':': single(token_kind::colon, 1); break;
      case '=':
        if (text_.substr(pos_, 2) == "==")
          single(token_kind::equal_equal, 2);
        else
          single(token_kind::assign, 1);
        break;
      case '<':
        if (text_.substr(pos_, 3) == "<->") {
          single(token_kind::concat, 3);
          break;
        }
        [[fallthrough]];
      default:
        single(token_kind::invalid, char_length(pos_));
        t.problem = "unexpected character";
        break;
    }
  }
  t.span.length = pos_ - start;
  t.space_after = pos_ < text_.size() && (is_blank(text_[pos_]) || text_[pos_] == '\n' || is_comment(text_, pos_));
  return t;
}

// number: digits ['.' digits*] | '.' digits, then [('e'|'E') ['+'|'-'] digits], then ['i'|'j'].
void lexer::lex_number(token& t) {
  std::size_t const start = pos_;
  while (pos_ < text_.size() && is_digit(text_[pos_])) ++pos_;
  if (pos_ < text_.size() && text_[pos_] == '.') {
    ++pos_;
    while (pos_ < text_.size() && is_digit(text_[pos_])) ++pos_;
  }
  if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
    std::size_t exponent = pos_ + 1;
    if (exponent < text_.size() && (text_[exponent] == '+' || text_[exponent] == '-')) ++exponent;
    // Without a digit the `e` is not an exponent; what follows is reported below as a bad suffix.
    if (exponent < text_.size() && is_digit(text_[exponent])) {
      pos_ = exponent;
      while (pos_ < text_.size() && is_digit(text_[pos_])) ++pos_;
    }
  }
  std::size_t const digits_end = pos_;
  t.kind = token_kind::number;
  if (pos_ < text_.size() && (text_[pos_] == 'i' || text_[pos_] == 'j') && !is_identifier_char(pos_ + 1, true)) {
    t.kind = token_kind::imaginary;
    ++pos_;
  }
  if (is_identifier_char(pos_, true)) {
    // `2x`, `1e`, `3in`: a number glued to a name is neither (Octave rejects these too).
    while (is_identifier_char(pos_, true)) pos_ += char_length(pos_);
    t.kind = token_kind::invalid;
    t.problem = "invalid number";
    return;
  }
  std::string const digits(text_.substr(start, digits_end - start));
  double value = 0;
  auto const result = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (result.ec == std::errc::result_out_of_range) {
    // A subnormal keeps the value strtod gives it; a number too small for even that would silently become 0, and
    // one too large has no value.
    bool const tiny = digits.find("e-") != std::string::npos || digits.find("E-") != std::string::npos;
    double const near = std::strtod(digits.c_str(), nullptr);
    if (tiny && near != 0) {
      t.value = near;
      return;
    }
    t.kind = token_kind::invalid;
    t.problem = tiny ? "number below the range of double, so it would be 0" : "number out of range";
    return;
  }
  t.value = value;
}

}  // namespace mathc::lang
