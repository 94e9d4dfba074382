// SPDX-License-Identifier: GPL-2.0-or-later
// tests/core/lang/lexer_test.cpp: tests core/lang/lexer.hpp, the tokens of `{source, tokens}` tables.
#include "core/lang/lexer.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using namespace mathc::lang;

namespace {

const char* kind_name(token_kind kind) {
  switch (kind) {
    case token_kind::end: return "end";
    case token_kind::newline: return "nl";
    case token_kind::number: return "num";
    case token_kind::imaginary: return "imag";
    case token_kind::identifier: return "id";
    case token_kind::invalid: return "invalid";
    default: return "op";
  }
}

/// The tokens of `text`, up to but not including `end`, as `kind:text` separated by spaces; a `_` before a
/// token marks space before it.
std::string tokens(const std::string& text) {
  lexer lex(text);
  std::string out;
  for (token t = lex.next(); t.kind != token_kind::end; t = lex.next()) {
    if (!out.empty()) out += ' ';
    if (t.space_before) out += '_';
    out += kind_name(t.kind);
    if (t.kind != token_kind::newline) out += ":" + text.substr(t.span.offset, t.span.length);
  }
  return out;
}

double value_of(const std::string& text) {
  lexer lex(text);
  return lex.next().value;
}

struct lex_case {
  const char* source;
  const char* tokens;
};

}  // namespace

TEST_CASE("tokens of Math-c text", "[core][lang][lexer]") {
  std::vector<lex_case> const table = {
      {"0.866025", "num:0.866025"},
      {"1e-3 .5 2. 2.5e3", "num:1e-3 _num:.5 _num:2. _num:2.5e3"},
      {"1i 4i 2.5e3i 1j", "imag:1i _imag:4i _imag:2.5e3i _imag:1j"},
      {"4-6i", "num:4 op:- imag:6i"},
      {"θ x0 _a pi i", "id:θ _id:x0 _id:_a _id:pi _id:i"},
      {"q°", "id:q op:°"},
      {"θ°'", "id:θ op:° op:'"},
      {"a == b = c", "id:a _op:== _id:b _op:= _id:c"},
      {"a <-> b", "id:a _op:<-> _id:b"},
      {"+-*/^():;,[]", "op:+ op:- op:* op:/ op:^ op:( op:) op:: op:; op:, op:[ op:]"},
      {"a // comment\nb % c\nc # d", "id:a _nl _id:b _nl _id:c"},
      {"a\n\tb", "id:a nl _id:b"},
      {"a$b", "id:a invalid:$ id:b"},
      {"2x", "invalid:2x"},
      {"1e", "invalid:1e"},
      {"3in", "invalid:3in"},
      {"1e400", "invalid:1e400"},
      {"a<b", "id:a invalid:< id:b"},
  };
  for (const auto& c : table) {
    INFO("source: " << c.source);
    CHECK(tokens(c.source) == c.tokens);
  }
}

TEST_CASE("number values", "[core][lang][lexer]") {
  CHECK(value_of("0.866025") == 0.866025);
  CHECK(value_of("1e-3") == 1e-3);
  CHECK(value_of(".5") == 0.5);
  CHECK(value_of("2.") == 2.0);
  CHECK(value_of("2.5e3i") == 2500.0);
  CHECK(value_of("4i") == 4.0);
  CHECK(value_of("1e-400") == 0.0);  // underflows to 0; 1e400 is an error
}

TEST_CASE("spaces after a token are recorded", "[core][lang][lexer]") {
  std::string const text = "[4 -6i 4 - 6i]";
  lexer lex(text);
  std::vector<token> all;
  for (token t = lex.next(); t.kind != token_kind::end; t = lex.next()) all.push_back(t);
  REQUIRE(all.size() == 8);
  CHECK(all[2].kind == token_kind::minus);
  CHECK(all[2].space_before);
  CHECK_FALSE(all[2].space_after);
  CHECK(all[5].kind == token_kind::minus);
  CHECK(all[5].space_before);
  CHECK(all[5].space_after);
}

TEST_CASE("the end of input is at the end of the text and repeats", "[core][lang][lexer]") {
  std::string const text = "a  ";
  lexer lex(text);
  CHECK(lex.next().kind == token_kind::identifier);
  token const end = lex.next();
  CHECK(end.kind == token_kind::end);
  CHECK(end.span.offset == 3);
  CHECK(lex.next().kind == token_kind::end);
}

TEST_CASE("a lexer can start in the middle of a text", "[core][lang][lexer]") {
  std::string const text = "holds x: a^b";
  lexer lex(text, 8);
  token const a = lex.next();
  CHECK(a.kind == token_kind::identifier);
  CHECK(a.span.offset == 9);
  CHECK(a.space_before);
}
