// SPDX-License-Identifier: GPL-2.0-or-later
// tests/proofs/constants_test.cpp: identities whose verdict turns on a decision about a constant (zero, sign,
// integer, degree) or on the real points of a condition, each with the outcome established by hand and at 400
// digits (tests/proofs/redteam/ has 372 more, with mpmath's truth). With X = (1 + sqrt(2)*1e-150)^(1e150 + 0.5),
// about exp(sqrt(2)) = 4.11325, which CLN's floats at 60 and 120 digits take for 1.
#include "core/lang/files.hpp"
#include "proofs/prove/degree.hpp"
#include "proofs/run/runner.hpp"

#include <catch2/catch.hpp>

#include <memory>

using namespace mathc;
using namespace mathc::proofs;

namespace {

std::string const X = "(1 + sqrt(2)*1e-150)^(1e150 + 0.5)";

result decide_one(const std::string& vars, const std::string& identity, std::size_t trials = 300) {
  std::string const body = "suite t\n" + (vars.empty() ? "" : "vars " + vars + "\n") + "holds it: " + identity + "\n";
  suite const s = parse_suite(std::make_shared<lang::source_file>(lang::source_file{"t.mcv", body}));
  REQUIRE(s.identities.size() == 1);
  run_options options;
  options.trials = trials;
  return decide(s.identities[0], options);
}

/// Whether `r` failed in evaluation with the evaluator's message containing `text`.
bool evaluation_failed(const result& r, const std::string& text) {
  return r.failure && r.failure->what == failure::kind::evaluation && r.failure->detail.find(text) != std::string::npos;
}

}  // namespace

TEST_CASE("the sign of a constant that rounds to another is certified", "[proofs][constants]") {
  // X - 2 is about 2.11325: its root is real and not 0, and |X - 2| is X - 2.
  CHECK(decide_one("", "real(sqrt(" + X + " - 2 + 0i)) == 0").got == verdict::refuted);
  CHECK(decide_one("", "abs(" + X + " - 2) == " + X + " - 2").got == verdict::proved);
  CHECK(decide_one("", "unitV(" + X + " - 2) == 1").got == verdict::proved);
  // X - 1 is not 0: no division by zero.
  result const divided = decide_one("k : real", "k/(" + X + " - 1) == k/(" + X + " - 1)");
  CHECK(divided.got == verdict::proved);
  // And a value printed beside the exact one is the ball's, not evalf()'s 1.
  result const printed = decide_one("", X + " == 4");
  REQUIRE(printed.got == verdict::refuted);
  REQUIRE(printed.counter);
  CHECK(printed.counter->sides.lhs_decimal == std::vector<std::string>{"4.11325"});
}

TEST_CASE("an index is an integer exactly, or a located error", "[proofs][constants]") {
  // ((1+sqrt(11))*(sqrt(11)-1) - 10)*2^60 + 1 is exactly 1.
  std::string const one = "U(((1+sqrt(11))*(sqrt(11)-1) - 10)*2^60 + 1)";
  CHECK(decide_one("U : quat", one + " == U(1)").got == verdict::proved);
  result const zero = decide_one("U : quat", one + " == U(0)");
  CHECK(zero.got == verdict::conditional);
  CHECK(zero.condition == std::optional<std::string>("U0-U1"));
  // The same index with its sum written in the other order: the same verdict in every process.
  CHECK(decide_one("U : quat", "U(1 + 2^60*((sqrt(11)-1)*(1+sqrt(11)) - 10)) == U(1)").got == verdict::proved);
  // Exactly 3, and 3.0000000000000004 in doubles: the trials take it for 3 (within 4 ulps), the exact path knows.
  CHECK(decide_one("U : quat", "U((0.1 + 0.2)*10) == U(3)").got == verdict::proved);
  CHECK(decide_one("U : quat", "U(sqrt(3)^2) == U(3)").got == verdict::proved);
  // 1 + 1e-20 is not an integer, though its double is 1.
  result const near = decide_one("U : quat", "U(1 + 1e-20) == U(1)");
  CHECK(near.got == verdict::error);
  CHECK(evaluation_failed(near, "is not an integer"));
  REQUIRE(near.diagnostic);
  CHECK(near.diagnostic->where().line == 3);
  CHECK(near.diagnostic->where().column == 13);  // after `holds it: U(`
  // 1 - 2.5e-301, 0 in doubles, whose root Calcium reads in 85 ms (hardening.sh's numerics hold the program to
  // reading it once: it read it at each trial until the timeout, and "timed out" was its error).
  result const far = decide_one("U : quat", "U((sqrt(1e300 + 1) - 1e150)*2e150) == U(1)");
  CHECK(far.got == verdict::error);
  CHECK(evaluation_failed(far, "is not an integer (about 1.00000)"));
}

TEST_CASE("a degree bound follows the exact value of an exponent", "[proofs][constants]") {
  // e = (1e16+1) - 1e16 is exactly 1 (0 in doubles): (k-1)^e*(k+1)^e + 1e30 is 1e30 + k^2 - 1, not 1e30.
  result const r = decide_one("k : real", "1e30 + (k-1)^((1e16+1) - 1e16)*(k+1)^((1e16+1) - 1e16) == 1e30");
  CHECK(r.got == verdict::conditional);
  CHECK(r.condition == std::optional<std::string>("(k+1) * (k-1)"));
  // The bound itself: degree 2, not 0.
  suite const s = parse_suite(std::make_shared<lang::source_file>(lang::source_file{
      "t.mcv", "suite t\nvars k : real\nholds it: (k-1)^((1e16+1) - 1e16)*(k+1)^((1e16+1) - 1e16) == 0\n"}));
  CHECK(numerator_degree_bound(s.identities[0]) == std::optional<std::size_t>(2));
}

TEST_CASE("a failed step of GiNaC is not a verdict", "[proofs][constants]") {
  // prem() refused the non-polynomial abs(sqrt(k)); abs(x) is now sqrt(x^2), and the identity is proved.
  CHECK(decide_one("k : real", "abs(sqrt(k)) == sqrt(k)").got == verdict::proved);
  CHECK(decide_one("k : real", "abs(k) == sqrt(k^2)").got == verdict::proved);
  CHECK(decide_one("k : real", "abs(k) == k").got == verdict::refuted);
}

TEST_CASE("real points of conditions of a lower dimension are found", "[proofs][constants][given]") {
  CHECK(decide_one("U : quat", "U(0) == 0 given sumsq(U) == 0").got == verdict::proved);
  CHECK(decide_one("U : quat", "U(0) == 1 given sumsq(U) == 0").got == verdict::refuted);
  // Motzkin's polynomial is 0 only where |k1| = |k2| = 1.
  std::string const motzkin = " given k1^4*k2^2 + k1^2*k2^4 - 3*k1^2*k2^2 + 1 == 0";
  CHECK(decide_one("k1 k2 : real", "k1 == 1" + motzkin).got == verdict::refuted);
  CHECK(decide_one("k1 k2 : real", "k1^2 == 1" + motzkin).got != verdict::refuted);
  // Where U(3) = -1, U(1)^2 = -U(2)^2 only at U(1) = U(2) = 0.
  CHECK(decide_one("U : quat", "U(1) == 1 given U(1)^2 == U(3)*U(2)^2 and U(3) == -1").got == verdict::refuted);
  CHECK(decide_one("U : quat", "U(1) == 0 given U(1)^2 == U(3)*U(2)^2 and U(3) == -1").got != verdict::error);
  // The coefficient sqrt(3 + 2*sqrt(2)) - 1 - sqrt(2) is exactly 0: the condition holds everywhere.
  CHECK(decide_one("U : quat", "U*x0 == U given U(3)*(sqrt(3 + 2*sqrt(2)) - 1 - sqrt(2)) == 0").got ==
        verdict::refuted);
  CHECK(decide_one("U : quat", "U(0) == U(0) given abs(U(0)) == U(0)").got != verdict::error);
  // cos(1)^2 + sin(1)^2 - 1 is 0 too (Calcium), and a condition 0 == 1 left by a zero coefficient has no point.
  CHECK(decide_one("U : quat", "U*x0 == U given U(3)*(cos(1)^2 + sin(1)^2 - 1) == 0").got == verdict::refuted);
  result const none = decide_one("k : real", "k == 7 given k*(sqrt(3 + 2*sqrt(2)) - 1 - sqrt(2)) == 1");
  CHECK(none.got == verdict::error);
  REQUIRE(none.failure);
  CHECK(none.failure->what == failure::kind::condition_without_real_points);
}

TEST_CASE("a root factor of a residual gives its polynomial condition", "[proofs][constants]") {
  // sqrt(s) = 1 exactly where s = 1: the identity holds on U(3) = 0 and on the unit sphere.
  result const r = decide_one("U : quat", "sqrt(sumsq(U))*U(3) == U(3)");
  CHECK(r.got == verdict::conditional);
  REQUIRE(r.condition);
  CHECK(r.condition->find("U3") != std::string::npos);
  CHECK(r.condition->find("U0^2+U1^2+U2^2+U3^2-1") != std::string::npos);
  // The sign of k follows from sqrt(k) being defined, also where the root itself has gone (sqrt(k)*sqrt(k) is k).
  CHECK(decide_one("k : real", "sqrt(k^3) == k*sqrt(k)").got == verdict::proved);
  CHECK(decide_one("k : real", "sqrt(k)*sqrt(k) == abs(k)").got == verdict::proved);
  CHECK(decide_one("k : real", "k^(1/2)*k^(1/2) == abs(k)").got == verdict::proved);
  CHECK(decide_one("k : real", "sqrt(k - 1)*sqrt(k - 1) == abs(k - 1)").got == verdict::proved);
  CHECK(decide_one("k : real", "sqrt(k)^2 == -k").got == verdict::conditional);
  CHECK(decide_one("k : real", "sqrt(k^2) == k").got == verdict::refuted);
}

TEST_CASE("false identities whose residual is a tiny constant are refuted", "[proofs][constants]") {
  CHECK(decide_one("", "(sqrt(1e300 + 1) - 1e150)*1e150 == 0").got == verdict::refuted);
  // (1+sqrt(2))^100 + (1-sqrt(2))^100 is an integer 5e-39 from (1+sqrt(2))^100.
  CHECK(decide_one("", "(1+sqrt(2))^100 == (1+sqrt(2))^100 + (1-sqrt(2))^100").got == verdict::refuted);
  // 0 at every integer k; not at k = 1/2.
  CHECK(decide_one("k : real", "1e-20*sin(pi*k) + k^2 + 1 == k^2 + 1").got == verdict::refuted);
  // True constants stay true.
  CHECK(decide_one("", "sqrt(3 + 2*sqrt(2)) == 1 + sqrt(2)").got == verdict::proved);
  CHECK(decide_one("", "cos(1)^2 + sin(1)^2 == 1").got == verdict::proved);
  CHECK(decide_one("", "(sqrt(1e300 + 1) - 1e150)*(sqrt(1e300 + 1) + 1e150) == 1").got == verdict::proved);
  // Decided by Calcium in QQ(sqrt(2)); normal() would expand each power into thousands of terms first.
  CHECK(decide_one("", "(1+sqrt(2))^3000*(sqrt(2)-1)^3000 == 1").got == verdict::proved);
  CHECK(decide_one("", "(1+sqrt(2))^3000*(sqrt(2)-1)^3000 == 1 + 1e-100").got == verdict::refuted);
}

TEST_CASE("a condition linear in a root is solved for it; trials on a sphere keep their inputs", "[proofs][given]") {
  CHECK(decide_one("k : real", "sqrt(k^2) == k given k == abs(k)").got == verdict::proved);
  CHECK(decide_one("k : real", "sqrt(k^2) == -k given k + abs(k) == 0").got == verdict::proved);
  CHECK(decide_one("k : real", "sqrt(k^2) == 1 given k == abs(k)").got == verdict::refuted);
  // Where it is defined U(0) is not 0, though GiNaC cancels 1/U(0) - 1/U(0): on U(1)*U(0) = 0, U(1) is 0.
  CHECK(decide_one("U : quat", "1/U(0) == 1/U(0) + U(1) given U(1)*U(0) == 0").got == verdict::proved);
  // Half of the normal draws have no real solution of sumsq(U) = 1 for any one component: they are moved toward
  // it, not thrown away.
  result const sphere = decide_one("U : quat", "U^U° == x0 given sumsq(U) == 1", 1000);
  CHECK(sphere.got == verdict::proved);
  CHECK(sphere.trials.run >= 800);
}

TEST_CASE("sums of squares as conditions are the zeros of each square", "[proofs][given]") {
  CHECK(decide_one("a b : real", "2*a*b == 1 given (a^2 + b^2 - 1)^2 + (a - b)^2 == 0").got == verdict::proved);
  CHECK(decide_one("a b : real", "a + b == sqrt(2) given (a^2 + b^2 - 1)^2 + (a - b)^2 == 0").got == verdict::refuted);
  CHECK(decide_one("k : real", "k^2 == 2 given (k^2 - 2)^2 == 0").got == verdict::proved);
  // k^3 = 2 has the one real point 2^(1/3), where k^2 is not 2.
  CHECK(decide_one("k : real", "k^2 == 2 given k^3 == 2").got == verdict::refuted);
}

TEST_CASE("a literal is the decimal it is written as, not its double", "[proofs][constants]") {
  // Each pair is one double: the exact path reads the digits, so the identity is false.
  CHECK(decide_one("", "1.00000000000000000001 == 1").got == verdict::refuted);
  CHECK(decide_one("", "9007199254740993 == 9007199254740992").got == verdict::refuted);
  CHECK(decide_one("", "9007199254740993 == 9007199254740992 + 1").got == verdict::proved);
  CHECK(decide_one("", "0.30000000000000001 == 0.3").got == verdict::refuted);
  CHECK(decide_one("", "0.1*3 == 0.3").got == verdict::proved);
  // The integer nearest (1+sqrt(2))^100, written out whole: 5.3e-39 below it, as (1-sqrt(2))^100 says.
  result const near = decide_one("", "(1+sqrt(2))^100 == 189482250299273866835746159841800035874");
  REQUIRE(near.got == verdict::refuted);
  REQUIRE(near.counter);
  CHECK(near.counter->sides.difference_decimal == std::vector<std::string>{"-5.27754e-39"});
  // An index written with more digits than a double holds is not an integer.
  result const index = decide_one("U : quat", "U(1.00000000000000000001) == U(1)");
  CHECK(index.got == verdict::error);
  CHECK(evaluation_failed(index, "is not an integer"));
}

TEST_CASE("an index that is exactly 1, though 0 in doubles, gives its condition", "[proofs][constants]") {
  // 1e20*(1+1e-20) - 1e20 is exactly 1, and 0 in doubles: the identity holds where U(1) = U(3).
  result const r = decide_one("U : quat", "U(1e20*(1+1e-20) - 1e20) == U(3)");
  CHECK(r.got == verdict::conditional);
  CHECK(r.condition == std::optional<std::string>("U1-U3"));
}

TEST_CASE("the degree bound of a product of 2001 factors with an exact exponent is 2001", "[proofs][constants]") {
  // e = (1e16+1) - 1e16 is exactly 1 and 0 in doubles, where the bound would be (0/2001)^8 = 0.
  std::string product;
  for (int j = -1000; j <= 1000; ++j) product += (j == -1000 ? "" : "*") + ("(k-(" + std::to_string(j) + "))^e");
  suite const s = parse_suite(std::make_shared<lang::source_file>(lang::source_file{
      "t.mcv", "suite t\nvars k : real\nlet e = (1e16+1) - 1e16\nholds it: 1e30 + " + product + " == 1e30\n"}));
  CHECK(numerator_degree_bound(s.identities[0]) == std::optional<std::size_t>(2001));
}

TEST_CASE("an identity defined nowhere is an error, not numeric", "[proofs][constants]") {
  // cos(k)^2 + sin(k)^2 - 1 is 0 for every k: every exact point divides by zero.
  result const r = decide_one("k : real", "k/(cos(k)^2+sin(k)^2-1) == k/(cos(k)^2+sin(k)^2-1)");
  CHECK(r.got == verdict::error);
  REQUIRE(r.failure);
  CHECK(r.failure->what != failure::kind::evaluation);
}

TEST_CASE("sumsq(B1) == 2^k1 in the inverse kinematics of proofs/suites/ik.mcv is decided", "[proofs][constants]") {
  // Once `prem: arguments must be polynomials over the rationals`, with no trial run. It is false: at k1 = 3 a
  // bone of length 3 has sumsq 9, not 8.
  std::string const ik = lang::read_file(MATHC_SUITES_DIR "/ik.mcv", std::size_t(1) << 20, "too large");
  std::string kept;  // the suite's setting: its lines up to the first identity
  for (std::size_t at = 0; at < ik.size();) {
    std::size_t const end = std::min(ik.find('\n', at), ik.size());
    std::string const line = ik.substr(at, end - at);
    if (line.rfind("holds", 0) == 0 || line.rfind("fails", 0) == 0) break;
    kept += line + "\n";
    at = end + 1;
  }
  suite const s = parse_suite(
      std::make_shared<lang::source_file>(lang::source_file{"ik.mcv", kept + "holds pow: sumsq(B1) == 2^k1\n"}));
  REQUIRE(s.identities.size() == 1);
  run_options options;
  options.trials = 300;
  result const r = decide(s.identities.back(), options);
  CHECK(r.got == verdict::refuted);
  CHECK(r.trials.run > 0);
}

TEST_CASE("a condition whose every coefficient is 0 keeps its trials and shrinks its counterexample", "[proofs][given]") {
  result const r = decide_one("U : quat", "U*x0 == U given U(3)*(sqrt(3 + 2*sqrt(2)) - 1 - sqrt(2)) == 0");
  REQUIRE(r.got == verdict::refuted);
  CHECK(r.trials.unsatisfiable == 0);
  REQUIRE(r.counter);
  REQUIRE(r.counter->inputs.size() == 1);
  auto const& c = r.counter->inputs[0].components;
  for (std::size_t k = 0; k < 3; ++k) CHECK(c[k] == std::complex<double>(0));
  CHECK(std::abs(c[3].real()) == 1);
}

TEST_CASE("a condition that is not a polynomial keeps its coefficients", "[proofs][given]") {
  // The fuzzer's: collect() refuses the root inside heronf(k, k, k); the condition is used as it is.
  CHECK_NOTHROW(decide_one("k : real", "k == k given unitV(heronf(k, k, k)) == 3 and k == 3"));
}
