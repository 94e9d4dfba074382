// SPDX-License-Identifier: GPL-2.0-or-later
// The REPL's interpreter (cli/repl.hpp): statements and session commands, one input at a time.
#include "cli/repl.hpp"

#include <catch2/catch.hpp>

#include <sstream>

using mathc::cli::interpreter;

TEST_CASE("statements keep their variables across inputs", "[cli][repl]") {
  interpreter s;
  CHECK(s.respond("U = [1 2 3 4];").out.empty());
  CHECK(s.respond("V = U^U").out == "V = [-28 4 6 8]\n");
  CHECK(s.respond("sumsq(U)").out == "ans = 30\n");
}

TEST_CASE("an error names its input and the session goes on", "[cli][repl]") {
  interpreter s;
  s.respond("a = 1");
  auto const r = s.respond("b = a + W");
  CHECK(r.err == "<input 2>:1:9: error: undefined name 'W'\nb = a + W\n        ^\n");
  CHECK(s.respond("a + 1").out == "ans = 2\n");
}

TEST_CASE("an open bracket asks for the next line; other errors at the end do not", "[cli][repl]") {
  interpreter s;
  CHECK(s.respond("V = [1 2").incomplete);
  CHECK(s.respond("V = [1 2\n3 4]").out == "V = [1 2 ;\n3 4]\n");
  CHECK(s.respond("function y = twice(x)").incomplete);
  CHECK(s.respond("function y = twice(x)\ny = 2*x;\nend").out.empty());
  CHECK(s.respond("twice(4)").out == "ans = 8\n");
  auto const dangling = s.respond("a = 1 +");
  CHECK_FALSE(dangling.incomplete);
  CHECK(dangling.err.starts_with("<input 4>:1:8: error: expected an expression, got end of input"));
}

TEST_CASE("format and digits set the significant digits printed", "[cli][repl]") {
  interpreter s;
  CHECK(s.respond("pi").out == "ans = 3.14159\n");
  s.respond("format long");
  CHECK(s.respond("pi").out == "ans = 3.141592653589793\n");
  CHECK(s.respond("[1/3 2]").out == "ans = [0.3333333333333333 2]\n");
  s.respond("digits 3");
  CHECK(s.respond("digits").out == "3\n");
  CHECK(s.respond("pi").out == "ans = 3.14\n");
  s.respond("format short");
  CHECK(s.respond("pi").out == "ans = 3.14159\n");
  CHECK(s.respond("digits 18").err == "error: digits takes a whole number from 1 to 17\n");
  CHECK(s.respond("digits 2x").err == "error: digits takes a whole number from 1 to 17\n");
  CHECK(s.respond("format wide").err == "error: format takes 'long' or 'short'\n");
  CHECK(s.respond("digits = 4").out == "digits = 4\n");  // an assignment, not the command
}

TEST_CASE("who lists the variables and clear forgets them", "[cli][repl]") {
  interpreter s;
  s.respond("U = [1 2 3 4]; z = 1+2i;");
  CHECK(s.respond("who").out == "  U          1x4 real\n  z          1x1 complex\n");
  CHECK(s.respond("clear U").err.empty());
  CHECK(s.respond("who").out == "  z          1x1 complex\n");
  CHECK(s.respond("clear U").err == "error: clear: no variable 'U'\n");
  s.respond("clear");
  CHECK(s.respond("who").out.empty());
  CHECK(s.respond("z").err.starts_with("<input 8>:1:1: error: undefined name 'z'"));
}

TEST_CASE("help comes from the built-in table", "[cli][repl]") {
  interpreter s;
  CHECK(s.respond("help dot").out ==
        "dot(a, b): the dot product of two vectors of one length, the left one conjugated\n"
        "  takes two vectors of one length\n");
  CHECK(s.respond("help x0").out == "x0: the quaternion [1 0 0 0], the identity of the Hamilton product\n");
  CHECK(s.respond("help conj").err == "error: 'conj' is not a built-in, constant or command (Math-c's complex "
                                      "conjugate is cj(x))\n");
  auto const all = s.respond("help").out;
  for (auto name : {"qinv(x)", "heronf(a, b, c)", "QuaternionMode(0|1)", "who", "format long|short"})
    CHECK_THAT(all, Catch::Contains(name));
  CHECK(s.respond("exit").quit);
}

TEST_CASE("completion offers commands, built-ins, constants and variables", "[cli][repl]") {
  interpreter s;
  s.respond("qq = 1; sumsquares = 2;");
  CHECK(s.completions("q") == std::vector<std::string>{"qinv", "qq", "quit"});
  CHECK(s.completions("sums") == std::vector<std::string>{"sumsq", "sumsquares"});
  CHECK(s.completions("x") == std::vector<std::string>{"x0"});
  CHECK(s.completions("zz").empty());
}

TEST_CASE("not at a terminal: line by line, exit status 2 after an error", "[cli][repl]") {
  std::istringstream in("a = 2\nb = [a\n3]\nqinv(Q)\na*3\n");
  std::ostringstream out, err;
  CHECK(mathc::cli::run_repl(in, out, err, false, "") == 2);
  CHECK(out.str() == "a = 2\nb = [2 ;\n3]\nans = 6\n");
  CHECK(err.str() == "<input 3>:1:6: error: undefined name 'Q'\nqinv(Q)\n     ^\n");
  std::istringstream open("v = [1 2\n");
  std::ostringstream out2, err2;
  CHECK(mathc::cli::run_repl(open, out2, err2, false, "") == 2);
  CHECK(err2.str().starts_with("<input 1>:1:9: error: expected ']' to close '[', got end of input"));
}
