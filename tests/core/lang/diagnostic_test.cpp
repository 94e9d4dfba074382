// SPDX-License-Identifier: GPL-2.0-or-later
// tests/core/lang/diagnostic_test.cpp: tests core/lang/diagnostic.hpp and core/lang/source.hpp: where an
// offset is, and the exact rendering of the parser's errors (`{bad source, rendered diagnostic}` tables).
#include "core/lang/diagnostic.hpp"

#include "core/lang/parser.hpp"
#include "core/lang/source.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using namespace mathc::lang;

namespace {

struct bad_case {
  std::string source;
  std::string rendered;
};

std::string program_error(const std::string& text) {
  source_file const file{"<eval>", text};
  try {
    parse_program(file);
  } catch (const mathc::error& e) {
    return render(file, e);
  }
  return "no error";
}

std::string expression_error(const std::string& text) {
  source_file const file{"<eval>", text};
  try {
    parse_expression(file);
  } catch (const mathc::error& e) {
    return render(file, e);
  }
  return "no error";
}

}  // namespace

TEST_CASE("locate counts lines and code points", "[core][lang][source]") {
  std::string const text = "ab\ncθd\n";
  auto at = [&](std::size_t offset) {
    location const l = locate(text, offset);
    return std::to_string(l.line) + ":" + std::to_string(l.column);
  };
  CHECK(at(0) == "1:1");
  CHECK(at(2) == "1:3");
  CHECK(at(3) == "2:1");
  CHECK(at(4) == "2:2");
  CHECK(at(6) == "2:3");  // θ is two bytes and one column
  CHECK(at(7) == "2:4");
  CHECK(at(8) == "3:1");
  CHECK(at(100) == "3:1");
  CHECK(at(0) == "1:1");
}

TEST_CASE("merge covers both spans", "[core][lang][source]") {
  source_span const a{2, 3}, b{10, 1};
  CHECK(merge(a, b).offset == 2);
  CHECK(merge(a, b).length == 9);
  CHECK(merge(b, a).length == 9);
  CHECK(merge(a, source_span{3, 1}).length == 3);
}

TEST_CASE("render puts a caret under the span", "[core][lang][diagnostic]") {
  source_file const file{"a.mcv", "x = 1\ny = qinv(U)\n"};
  SECTION("a caret and a tilde per further code point") {
    CHECK(render(file, {10, 4}, "m") == "a.mcv:2:5: error: m\ny = qinv(U)\n    ^~~~\n");
  }
  SECTION("an empty span is a caret") {
    CHECK(render(file, {10, 0}, "m") == "a.mcv:2:5: error: m\ny = qinv(U)\n    ^\n");
  }
  SECTION("a span running past its line is underlined to the end of the line") {
    CHECK(render(file, {4, 8}, "m") == "a.mcv:1:5: error: m\nx = 1\n    ^\n");
  }
  SECTION("the end of a text ending in a newline is just past its last character") {
    CHECK(render(file, {file.text.size(), 0}, "m") == "a.mcv:2:12: error: m\ny = qinv(U)\n           ^\n");
  }
  SECTION("the end of a text without a final newline") {
    source_file const f{"a.mcv", "x = ("};
    CHECK(render(f, {5, 0}, "m") == "a.mcv:1:6: error: m\nx = (\n     ^\n");
  }
  SECTION("an empty text") {
    CHECK(render(source_file{"e", ""}, {0, 0}, "m") == "e:1:1: error: m\n\n^\n");
  }
  SECTION("a carriage return is not shown") {
    source_file const f{"w.mcv", "a = 1\r\nb = $\r\n"};
    CHECK(render(f, {11, 1}, "m") == "w.mcv:2:5: error: m\nb = $\n    ^\n");
  }
}

TEST_CASE("the style guide's example renders as shown", "[core][lang][diagnostic]") {
  // STYLE.md, "Errors": a suite line whose expression is read with parse_expression_at.
  source_file const file{"proofs/suites/cb.mcv", "# CB inverses\n\nholds inv_right: U^qinv(U == x0\n"};
  std::size_t offset = file.text.find(':') + 1;
  try {
    parse_expression_at(file, offset);
    FAIL("no error");
  } catch (const mathc::error& e) {
    CHECK(render(file, e) ==
          "proofs/suites/cb.mcv:3:27: error: expected ')' to close '(', got '=='\n"
          "holds inv_right: U^qinv(U == x0\n"
          "                          ^~\n");
  }
}

TEST_CASE("parse errors of programs, rendered", "[core][lang][diagnostic][parser]") {
  std::vector<bad_case> const table = {
      {"x = (1 + 2",
       "<eval>:1:11: error: expected ')' to close '(', got end of input\n"
       "x = (1 + 2\n"
       "          ^\n"},
      {"x = (1 + 2\n",
       "<eval>:1:11: error: expected ')' to close '(', got end of input\n"
       "x = (1 + 2\n"
       "          ^\n"},
      {"f(1 2)",
       "<eval>:1:5: error: expected ')' to close '(', got '2'\n"
       "f(1 2)\n"
       "    ^\n"},
      {"(a == b)",
       "<eval>:1:4: error: expected ')' to close '(', got '=='\n"
       "(a == b)\n"
       "   ^~\n"},
      {"a = 1\nb = (2 +\n   3\nc",
       "<eval>:4:1: error: expected ')' to close '(', got 'c'\n"
       "c\n"
       "^\n"},
      {"x = [1 2]]",
       "<eval>:1:10: error: expected ';', ',' or end of line, got ']'\n"
       "x = [1 2]]\n"
       "         ^\n"},
      {"]",
       "<eval>:1:1: error: expected an expression, got ']'\n"
       "]\n"
       "^\n"},
      {"x = [1 2",
       "<eval>:1:9: error: expected ']' to close '[', got end of input\n"
       "x = [1 2\n"
       "        ^\n"},
      {"x = [1 2)",
       "<eval>:1:9: error: expected ']' to close '[', got ')'\n"
       "x = [1 2)\n"
       "        ^\n"},
      {"x = [1, ]",
       "<eval>:1:9: error: expected an expression, got ']'\n"
       "x = [1, ]\n"
       "        ^\n"},
      {"x = [, 1]",
       "<eval>:1:6: error: expected an expression, got ','\n"
       "x = [, 1]\n"
       "     ^\n"},
      {"a = 1 +",
       "<eval>:1:8: error: expected an expression, got end of input\n"
       "a = 1 +\n"
       "       ^\n"},
      {"a = 1 +\nb = 2",
       "<eval>:1:8: error: expected an expression, got end of line\n"
       "a = 1 +\n"
       "       ^\n"},
      {"a = 2 $ 3",
       "<eval>:1:7: error: unexpected character '$'\n"
       "a = 2 $ 3\n"
       "      ^\n"},
      {"a = b {1}",
       "<eval>:1:7: error: unexpected character '{'\n"
       "a = b {1}\n"
       "      ^\n"},
      {"a = 2x + 1",
       "<eval>:1:5: error: invalid number '2x'\n"
       "a = 2x + 1\n"
       "    ^~\n"},
      {"a = 1e400",
       "<eval>:1:5: error: number out of range '1e400'\n"
       "a = 1e400\n"
       "    ^~~~~\n"},
      {"a == b == c",
       "<eval>:1:8: error: '==' cannot be chained\n"
       "a == b == c\n"
       "       ^~\n"},
      {"a = b = c",
       "<eval>:1:7: error: expected ';', ',' or end of line, got '='\n"
       "a = b = c\n"
       "      ^\n"},
      {"V(1:3",
       "<eval>:1:6: error: expected ')' to close '(', got end of input\n"
       "V(1:3\n"
       "     ^\n"},
      {"x = a:b",
       "<eval>:1:6: error: a range a:b is only an index in Math-c, as in q(1:3); write a vector's elements: "
       "[1 2 3 4]\n"
       "x = a:b\n"
       "     ^\n"},
      // Assignment targets: a name, an indexed name, or a row of names.
      {"1 = 2",
       "<eval>:1:1: error: invalid assignment target\n"
       "1 = 2\n"
       "^\n"},
      {"a + b = 2",
       "<eval>:1:1: error: invalid assignment target\n"
       "a + b = 2\n"
       "^~~~~\n"},
      {"[a 1] = f",
       "<eval>:1:4: error: invalid assignment target\n"
       "[a 1] = f\n"
       "   ^\n"},
      {"[a -b] = f",
       "<eval>:1:4: error: invalid assignment target\n"
       "[a -b] = f\n"
       "   ^~\n"},
      {"[a; b] = f",
       "<eval>:1:1: error: invalid assignment target\n"
       "[a; b] = f\n"
       "^~~~~~\n"},
      {"[a\nb] = f",
       "<eval>:1:1: error: invalid assignment target\n"
       "[a\n"
       "^~\n"},
      {"[] = f",
       "<eval>:1:1: error: invalid assignment target\n"
       "[] = f\n"
       "^~\n"},
      {"(a) = 1",
       "<eval>:1:1: error: invalid assignment target\n"
       "(a) = 1\n"
       "^~~\n"},
      {"f() = 1",
       "<eval>:1:1: error: invalid assignment target\n"
       "f() = 1\n"
       "^~~\n"},
      {"q' = 1",
       "<eval>:1:1: error: invalid assignment target\n"
       "q' = 1\n"
       "^~\n"},
      // Columns count code points, and tabs are copied into the caret line.
      {"θ = θ + )",
       "<eval>:1:9: error: expected an expression, got ')'\n"
       "θ = θ + )\n"
       "        ^\n"},
      {"a = 1θ",
       "<eval>:1:5: error: invalid number '1θ'\n"
       "a = 1θ\n"
       "    ^~\n"},
      {"\tx = (1 +\t== 2)",
       "<eval>:1:11: error: expected an expression, got '=='\n"
       "\tx = (1 +\t== 2)\n"
       "\t        \t^~\n"},
      {"x = 1\n\tθ = [θ θ;\n\t\tθ\t(]",
       "<eval>:3:6: error: expected an expression, got ']'\n"
       "\t\tθ\t(]\n"
       "\t\t \t ^\n"},
      // Nesting beyond max_nesting stops at the token where it was exceeded. The line is longer than 100 code
      // points, so it is shown from 40 before the caret, marked by `...`.
      {"x = " + std::string(300, '(') + "1",
       "<eval>:1:261: error: expression nested too deeply (more than 256 levels)\n"
       "..." + std::string(84, '(') + "1\n" + std::string(43, ' ') + "^\n"},
      {"x = " + std::string(300, '[') + "1",
       "<eval>:1:261: error: expression nested too deeply (more than 256 levels)\n"
       "..." + std::string(84, '[') + "1\n" + std::string(43, ' ') + "^\n"},
      // Cut at both ends, the caret 40 code points in; θ is one code point of two bytes.
      {"x = " + std::string(150, '1') + "+@+" + [] { std::string t; for (int k = 0; k < 150; ++k) t += "θ"; return t; }(),
       "<eval>:1:156: error: unexpected character '@'\n"
       "..." + std::string(39, '1') + "+@+" + [] { std::string t; for (int k = 0; k < 58; ++k) t += "θ"; return t; }() +
           "...\n" + std::string(43, ' ') + "^\n"},
  };
  for (const auto& c : table) {
    INFO("source: " << c.source);
    CHECK(program_error(c.source) == c.rendered);
  }
}

TEST_CASE("parse errors of a single expression, rendered", "[core][lang][diagnostic][parser]") {
  std::vector<bad_case> const table = {
      {"1 + 2]",
       "<eval>:1:6: error: expected end of input, got ']'\n"
       "1 + 2]\n"
       "     ^\n"},
      {"U*V == x0 given V(3) == 0",
       "<eval>:1:11: error: expected end of input, got 'given'\n"
       "U*V == x0 given V(3) == 0\n"
       "          ^~~~~\n"},
      {"a = 1",
       "<eval>:1:3: error: expected end of input, got '='\n"
       "a = 1\n"
       "  ^\n"},
      {"a;",
       "<eval>:1:2: error: expected end of input, got ';'\n"
       "a;\n"
       " ^\n"},
      {"a\nb",
       "<eval>:2:1: error: expected end of input, got 'b'\n"
       "b\n"
       "^\n"},
      {"(1 +\n",
       "<eval>:1:5: error: expected an expression, got end of input\n"
       "(1 +\n"
       "    ^\n"},
      {"",
       "<eval>:1:1: error: expected an expression, got end of input\n"
       "\n"
       "^\n"},
      {"a $",
       "<eval>:1:3: error: unexpected character '$'\n"
       "a $\n"
       "  ^\n"},
      {"a \x01",
       "<eval>:1:3: error: unexpected character '\\x01'\n"
       "a \xEF\xBF\xBD\n"
       "  ^\n"},
  };
  for (const auto& c : table) {
    INFO("source: " << c.source);
    CHECK(expression_error(c.source) == c.rendered);
  }
}
