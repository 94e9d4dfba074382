// SPDX-License-Identifier: GPL-2.0-or-later
// tests/cli/eval_test.cpp: `mathc-verify eval` as a function: what it prints, what it refuses, and its status.
#include "cli/cli.hpp"

#include <catch2/catch.hpp>

#include <sstream>
#include <string>

namespace {

struct run_result {
  int status;
  std::string out, err;
};

run_result run_eval(const std::string& text, mathc::quat_mode mode = mathc::quat_mode::standard) {
  std::ostringstream out, err;
  int const status = mathc::cli::eval(text, "<eval>", out, err, mode);
  return {status, out.str(), err.str()};
}

}  // namespace

TEST_CASE("eval prints assignments, bare expressions and lone names as Math-c does", "[cli][eval]") {
  CHECK(run_eval("A = heronf(3, 4, 5)").out == "A = 6\n");
  CHECK(run_eval("V = [1 2 3 4]; V").out == "ans = [1 2 3 4]\n");
  CHECK(run_eval("[1 2 3 4]*x0").out == "ans = [1 2 3 -4]\n");
  SECTION("an indexed assignment prints the whole variable") {
    CHECK(run_eval("V = [1 2 3 4]; V(0) = 9").out == "V = [9 2 3 4]\n");
  }
  SECTION("destructuring assigns top-level items") {
    CHECK(run_eval("[k1 k2 r] = [3 5 [2 4 3 0]]").out == "k1 = 3\nk2 = 5\nr = [2 4 3 0]\n");
  }
  SECTION("complex numbers") {
    CHECK(run_eval("z = [1-2i 3i -4 0.5+0.25i]").out == "z = [1-2i 3i -4 0.5+0.25i]\n");
  }
  SECTION("a column vector prints one row per line") { CHECK(run_eval("[1; 2i]").out == "ans = [1 ;\n2i]\n"); }
  SECTION("ans holds the last bare expression") { CHECK(run_eval("2+3; ans*2").out == "ans = 10\n"); }
}

TEST_CASE("QuaternionMode holds for what follows in the scope", "[cli][eval][mode]") {
  auto const r = run_eval("A = [1 0 0 0] + 1i*[0 1 0 0]; A^A\nQuaternionMode(1)\nA^A\nQuaternionMode(0); A^A");
  CHECK(r.out == "ans = [2 2i 0 0]\nans = [1 2i 0 0]\nans = [2 2i 0 0]\n");
}

TEST_CASE("eval in the dual mode starts in QuaternionMode(1)", "[cli][eval][mode]") {
  CHECK(run_eval("A = [1 0 0 0] + 1i*[0 1 0 0]; A^A", mathc::quat_mode::dual).out == "ans = [1 2i 0 0]\n");
}

TEST_CASE("format and digits lines set the digits as at the REPL", "[cli][eval][format]") {
  CHECK(run_eval("format long\npi\nformat short\npi\ndigits 3\npi").out ==
        "ans = 3.141592653589793\nans = 3.14159\nans = 3.14\n");
  SECTION("a variable named format is not the command") { CHECK(run_eval("format = 2; format*3").out == "ans = 6\n"); }
  SECTION("a bad argument is an error at its line, and exits 2") {
    auto const r = run_eval("x = 1\nformat wide");
    CHECK(r.status == mathc::cli::exit_bad_input);
    CHECK(r.err == "<eval>:2: error: format takes 'long' or 'short'\n");
  }
  SECTION("an error after a format line keeps the line and column of the whole text") {
    auto const r = run_eval("x = 1\nformat long\nz = W");
    CHECK(r.err.rfind("<eval>:3:5: error: undefined name 'W'", 0) == 0);
  }
}

TEST_CASE("a parse error runs nothing and exits 2", "[cli][eval][error]") {
  auto const r = run_eval("a = 1\nb = (2");
  CHECK(r.status == mathc::cli::exit_bad_input);
  CHECK(r.out.empty());
  CHECK(r.err == "<eval>:2:7: error: expected ')' to close '(', got end of input\nb = (2\n      ^\n");
}

TEST_CASE("a runtime error names the place, after the statements before it ran", "[cli][eval][error]") {
  auto const r = run_eval("a = 1\nb = a*[1 2 3]*[1 2 3 4]");
  CHECK(r.status == mathc::cli::exit_bad_input);
  CHECK(r.out == "a = 1\n");
  CHECK(r.err ==
        "<eval>:2:5: error: * between 1x3 and 1x4 (the CB product takes two 4-vectors of the same orientation; a "
        "matrix product needs the inner sizes to agree)\nb = a*[1 2 3]*[1 2 3 4]\n    ^~~~~~~~~~~~~~~~~~~\n");
}

TEST_CASE("errors of each class", "[cli][eval][error]") {
  CHECK_THAT(run_eval("V = [1 2 3 4]; V(4)").err, Catch::Contains("V(4) but V has 4 elements, indexed from 0"));
  CHECK_THAT(run_eval("V = [1 2 3 4]; V(1:5)").err, Catch::Contains("V(1:5) but V has 4 elements, indexed from 0"));
  CHECK_THAT(run_eval("foo(1)").err, Catch::Contains("undefined function 'foo'"));
  CHECK_THAT(run_eval("qinv(1, 2)").err, Catch::Contains("qinv takes 1 argument, got 2"));
  CHECK_THAT(run_eval("[1 2] + [1 2 3]").err, Catch::Contains("+ between 1x2 and 1x3"));
  CHECK_THAT(run_eval("[1 2; 3 4 5]").err, Catch::Contains("vertical dimensions mismatch (1x2 vs 1x3)"));
  CHECK_THAT(run_eval("1/0").err, Catch::Contains("division by zero"));
  CHECK_THAT(run_eval("qinv([1 2 3])").err, Catch::Contains("qinv: expected a quaternion (1x4 or 4x1), got 1x3"));
  CHECK_THAT(run_eval("x = QuaternionMode(1)").err, Catch::Contains("QuaternionMode(...) is a statement"));
  CHECK_THAT(run_eval("cinv([1i 0 0 0])").err, Catch::Contains("cinv: expected a real quaternion (1x4 or 4x1), got a complex 1x4"));
  CHECK_THAT(run_eval("[1 2 3 4](0)").err, Catch::Contains("error"));
}

TEST_CASE("deeply nested input is an error, not a stack overflow", "[cli][eval][error]") {
  auto const brackets = run_eval(std::string(10000, '[') + "1" + std::string(10000, ']'));
  CHECK(brackets.status == mathc::cli::exit_bad_input);
  CHECK_THAT(brackets.err, Catch::Contains("nested too deeply"));
  auto const parens = run_eval(std::string(10000, '(') + "1" + std::string(10000, ')'));
  CHECK(parens.status == mathc::cli::exit_bad_input);

}

TEST_CASE("a flat chain of any length evaluates", "[cli][eval]") {
  std::string chain = "1";
  for (int k = 0; k < 200000; ++k) chain += k % 2 ? "+1" : "-1+2";
  auto const sum = run_eval(chain);
  CHECK(sum.status == mathc::cli::exit_ok);
  CHECK(sum.out == "ans = 200001\n");
}
