// SPDX-License-Identifier: GPL-2.0-or-later
// tests/cli/doctest_test.cpp: the `>>>` transcript runner and its comparison of printed numbers.
#include "cli/doctest.hpp"

#include <catch2/catch.hpp>

using mathc::cli::outputs_match;
using mathc::cli::run_doctest;

TEST_CASE("outputs match to 5 significant digits", "[cli][doctest]") {
  CHECK(outputs_match("B1 = [-1.11575 2.69858 -0.687605 0]\n", "B1 = [-1.115752 2.698581 -0.6876049 0]\n"));
  CHECK_FALSE(outputs_match("B2 = [3.11575 1.30142 3.6876 0]\n", "B2 = [3.11575 1.30142 3.6877 0]\n"));
  CHECK_FALSE(outputs_match("ans = 5\n", "ans = 4\n"));
  SECTION("names and punctuation must be equal") {
    CHECK_FALSE(outputs_match("B1 = [1 2]\n", "B2 = [1 2]\n"));
    CHECK_FALSE(outputs_match("ans = [1 2]\n", "ans = [1 2 3]\n"));
    CHECK_FALSE(outputs_match("ans = [1 ;\n2]\n", "ans = [1 2]\n"));
  }
  SECTION("a residue near zero compares with an absolute tolerance") {
    CHECK(outputs_match("ans = [-1.11022e-16 3.09838 0.698263 4.53328]\n",
                        "ans = [1.11022e-16 3.09838 0.698263 4.53328]\n"));
    CHECK(outputs_match("ans = [3.09838 0.698263 4.53328 0]\n", "ans = [3.09838 0.698263 4.53328 5.55112e-17]\n"));
    CHECK_FALSE(outputs_match("ans = [3.09838 0.698263 4.53328 0]\n", "ans = [3.09838 0.698263 4.53328 0.01]\n"));
  }
  SECTION("complex numbers compare by modulus") {
    CHECK(outputs_match("cB = [3i ;\n4+3i]\n", "cB = [-1.33227e-15+3i ;\n4+3i]\n"));
    CHECK(outputs_match("cB = [2.0123-0.012297i 0]\n", "cB = [2.0123-0.012297i 2e-16-2e-16i]\n"));
    CHECK_FALSE(outputs_match("z = 3i\n", "z = 3\n"));
  }
}

TEST_CASE("run_doctest runs transcripts and reports mismatches by line", "[cli][doctest]") {
  auto const report = run_doctest(
      "Prose.\n"
      "\n"
      "    >>> a = 2;\n"
      "    >>> a^2\n"
      "    ans = 4\n"
      "    >>> a*3\n"
      "    ans = 7\n"
      "\n"
      "    >>> a\n"
      "    error: undefined name 'a'\n");
  CHECK(report.examples == 4);
  REQUIRE(report.failures.size() == 1);
  CHECK(report.failures[0].line == 6);
  CHECK(report.failures[0].expected == "ans = 7\n");
  CHECK(report.failures[0].got == "ans = 6\n");
}

TEST_CASE("a statement expected to fail must fail with the message", "[cli][doctest]") {
  CHECK(run_doctest(">>> qinv([0 0 0 0])\nerror: not invertible\n").failures.empty());
  CHECK(run_doctest(">>> qinv([1 0 0 0])\nerror: not invertible\n").failures.size() == 1);
  CHECK(run_doctest(">>> qinv([0 0 0 0])\nerror: shape\n").failures.size() == 1);
  SECTION("and a silent statement must print nothing") { CHECK(run_doctest(">>> 1+1\n").failures.size() == 1); }
}

TEST_CASE("a ... line continues the statement above it, so a definition is one example", "[cli][doctest][function]") {
  auto const report = run_doctest(
      ">>> function W = twice(U)\n"
      "...   W = 2*U;\n"
      "... end\n"
      ">>> twice([1 2 3 4])\n"
      "ans = [2 4 6 8]\n"
      ">>> twice(1, 2)\n"
      "error: twice takes 1 argument, got 2\n");
  CHECK(report.examples == 3);
  CHECK(report.failures.empty());
}
