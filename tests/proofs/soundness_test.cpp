// SPDX-License-Identifier: GPL-2.0-or-later
// tests/proofs/soundness_test.cpp: verdicts that were once wrong, each with the outcome a careful person checks by
// hand: no false proof, no condition that restates the identity or lies where it is undefined, no lost condition,
// no vacuous pass, counterexamples exactly on the condition.
#include "proofs/exact/exact_points.hpp"
#include "proofs/prove/prove.hpp"
#include "proofs/run/runner.hpp"

#include "tests/support/error_matchers.hpp"

#include <catch2/catch.hpp>

#include <memory>

using namespace mathc;
using namespace mathc::proofs;

namespace {

result decide_one(const std::string& body, std::size_t trials = 300) {
  suite const s = parse_suite(std::make_shared<lang::source_file>(lang::source_file{"t.mcv", "suite t\n" + body}));
  REQUIRE(s.identities.size() == 1);
  run_options options;
  options.trials = trials;
  return decide(s.identities[0], options);
}

/// The component values of input `name` in a counterexample, as doubles.
std::vector<std::complex<double>> input_of(const counterexample& c, const std::string& name) {
  for (const auto& v : c.inputs)
    if (v.name == name) return v.components;
  FAIL("no input " << name);
  return {};
}

}  // namespace

TEST_CASE("a solved condition keeps the branch where the coefficient is 0", "[proofs][soundness][given]") {
  // U(3)*U(2) = 0 is U3 = 0 or U2 = 0; on U2 = 0, U = [0 0 0 1] gives U*x0 - U = [0 0 0 -2].
  result const r = decide_one("vars U : quat\nholds wrong: U*x0 == U given U(3)*U(2) == 0\n");
  CHECK(r.got == verdict::refuted);
  REQUIRE(r.counter);
  CHECK(r.counter->exact);
  auto const u = input_of(*r.counter, "U");
  CHECK(u[3] != 0.0);
  CHECK(u[2] * u[3] == 0.0);  // exactly on the condition, on the branch U2 = 0
  SECTION("the prover alone finds the branch, without trials") {
    result const p = decide_one("vars U : quat\nholds wrong: U*x0 == U given U(3)*U(2) == 0\n", 0);
    CHECK(p.got == verdict::refuted);
    REQUIRE(p.counter);
    auto const v = input_of(*p.counter, "U");
    CHECK(v[3] != 0.0);
    CHECK(v[2] == 0.0);
  }
  SECTION("on the factor that does suffice it is proved") {
    CHECK(decide_one("vars U : quat\nholds right: U*x0 == U given U(3) == 0\n").got == verdict::proved);
  }
}

TEST_CASE("principal roots: identities of norms through sqrt are proved", "[proofs][soundness][roots]") {
  for (const char* statement : {"sqrt(sumsq(U^V)) == sqrt(sumsq(U))*sqrt(sumsq(V))",
                                "unitV(U)*unitV(V) == unitV(U*V)",
                                "unitV(U)^unitV(V)° == unitV(U^V°)"}) {
    CAPTURE(statement);
    result const r = decide_one(std::string("vars U V : quat\nholds it: ") + statement + "\n");
    CHECK(r.got == verdict::proved);
    CHECK_FALSE(r.condition);
  }
  SECTION("a sign error among roots is refuted, never given a condition that restates it") {
    result const r = decide_one("vars U V : quat\nfails it: sqrt(sumsq(U^V)) == -sqrt(sumsq(U))*sqrt(sumsq(V))\n");
    CHECK(r.got != verdict::proved);
    CHECK_FALSE(r.condition);
  }
}

TEST_CASE("a factor with a constant term is a condition, not a sum of squares", "[proofs][soundness][condition]") {
  // U^U° = sumsq(U)*x0, so U^U° == x0 holds exactly on the unit sphere.
  result const r = decide_one("vars U : quat\nfails unit: U^U° == x0\n");
  CHECK(r.got == verdict::conditional);
  CHECK(r.condition == std::optional<std::string>("U0^2+U1^2+U2^2+U3^2-1"));
  REQUIRE(r.counter);
  CHECK(r.counter->exact);
  SECTION("and given that condition it is proved") {
    CHECK(decide_one("vars U : quat\nholds unit: U^U° == x0 given sumsq(U) == 1\n").got == verdict::proved);
  }
  SECTION("a sum of squares plus a constant is never 0, so never a condition") {
    result const s = decide_one("vars U : quat\nfails off: (sumsq(U) + 1)*x0 == 0*x0\n");
    CHECK(s.got == verdict::refuted);
    CHECK_FALSE(s.condition);
  }
}

TEST_CASE("a condition with no real solution is an error, never a pass", "[proofs][soundness][given]") {
  for (const char* condition : {"0 == 1", "sumsq(U) == -1"}) {
    CAPTURE(condition);
    result const r = decide_one(std::string("vars U : quat\nholds vacuous: U == x0 given ") + condition + "\n");
    CHECK(r.got == verdict::error);
    CHECK_FALSE(r.ok());
    REQUIRE(r.failure);
    CHECK(r.failure->what == failure::kind::condition_without_real_points);
  }
}

TEST_CASE("small errors under a condition are refuted exactly on it", "[proofs][soundness][given]") {
  struct example {
    const char* body;
    const char* input;
  };
  for (const example& e : {example{"vars B : quat\nholds wrong: B*x0 == 1.000001*B given B(3) == 0\n", "B"},
                           example{"vars U : quat\nholds wrong: cinv(U)*U == x0 + 1e-12*x0 given U(3) == 0\n", "U"}}) {
    CAPTURE(e.body);
    result const r = decide_one(e.body);
    CHECK(r.got == verdict::refuted);
    REQUIRE(r.counter);
    CHECK(r.counter->exact);
    CHECK(input_of(*r.counter, e.input)[3] == 0.0);
    bool any_nonzero = false;
    for (const auto& d : r.counter->difference) any_nonzero = any_nonzero || d != "0";
    CHECK(any_nonzero);
  }
}

TEST_CASE("conditions are sets where the identity is defined and holds", "[proofs][soundness][condition]") {
  SECTION("a 1e-12 shift has no condition: -sumsq(S) is not one") {
    result const r = decide_one("vars S V : quat\nfails shift: sumsq(unitV(S)*V) == sumsq(V) + 1e-12\n");
    CHECK(r.got == verdict::refuted);
    CHECK_FALSE(r.condition);
  }
  SECTION("a factor that vanishes only where the identity is undefined is not a condition") {
    // |c|^2, c = [T1 T2 T3] x [N1 N2 N3], is 0 only where n = c/|c| is undefined: the residual -|c|^2 is
    // otherwise never 0 on the reals, whatever its expanded terms look like.
    result const r = decide_one(
        "vars T N : quat\nlet c = [0 T(1) T(2) T(3)]^[0 N(1) N(2) N(3)]\nlet n = [c(1) c(2) c(3)]/sqrt(sumsq([c(1) c(2) c(3)]))\n"
        "fails m: sumsq([c(1) c(2) c(3)])*(sumsq(n) - 2) == 0\n");
    CHECK(r.got == verdict::refuted);
    CHECK_FALSE(r.condition);
  }
  SECTION("a large factor is kept, and the text says so") {
    result const r = decide_one("vars U V S : quat\nvars k : real\nfails big: k*(dot(U^V, S) - 1) == 0\n");
    CHECK(r.got == verdict::conditional);
    REQUIRE(r.condition_factors.size() == 2);
    CHECK(std::any_of(r.condition_factors.begin(), r.condition_factors.end(),
                      [](const condition_factor& f) { return f.terms == 17; }));  // the text report names it
    CHECK(r.condition->size() > 100);  // the JSON report and the baseline carry the whole of it
  }
}

TEST_CASE("roots under a solved condition: no false proof, no false refutation", "[proofs][soundness][roots]") {
  struct example {
    const char* vars;
    const char* statement;
  };
  // Each is false on a piece of its condition that the solved branches miss (b = 0, k >= 0): once proved when a
  // solution with a root in it was put into that root's own radicand.
  for (const example& e : {
           example{"k a b : real", "2*a*k^2 - a^2*b*sqrt(k^2) == 0 given [k-sqrt(k^2)+a*b 0 0 0] == [0 0 0 0]"},
           example{"k a b w : real", "2*a*k^2 - a^2*b*sqrt(k^2) == 0 given k - sqrt(k^2) + a*b + w*i == 0"},
           example{"U : quat\nvars a b : real",
                   "2*a*U(0)^2 == a^2*b*sqrt(sumsq(U)) given [U(1) U(2) U(3) U(0)+a*b] == [0 0 0 sqrt(sumsq(U))]"},
           example{"k y w : real", "sqrt(k^2)*(2*k + y) == 0 given k - sqrt(k^2) + y + w*i == 0"},
           example{"U V : quat", "sumsq(V) == 0 given U == unitV(V)"},
           example{"k y w : real", "k^2 == 5 given k - sqrt(k^2+y) + w*i == 0"},
           example{"k w : real", "k == 1 given k - sqrt(k) - 2 + w*i == 0"},
       }) {
    CAPTURE(e.statement);
    result const r = decide_one(std::string("vars ") + e.vars + "\nholds wrong: " + e.statement + "\n");
    CHECK(r.got == verdict::refuted);
    REQUIRE(r.counter);
    CHECK(r.counter->exact);
  }
  SECTION("true ones through roots in the condition") {
    CHECK(decide_one("vars U V : quat\nholds unit: sumsq(U) == 1 given U == unitV(V)\n").got == verdict::proved);
    CHECK(decide_one("vars k : real\nholds four: k == 4 given sqrt(k) == 2\n").got == verdict::proved);
  }
  SECTION("a nested root whose square brings itself back ends, and is refuted where it is false") {
    // sqrt(k - 2*sqrt(k) + 1) is |sqrt(k) - 1|: at k = 0 the sides are 1 and -1.
    CHECK(decide_one("vars k : real\nholds nested: sqrt(k - 2*sqrt(k) + 1) == sqrt(k) - 1\n").got == verdict::refuted);
  }
  SECTION("where heronf has no triangle, the identity is undefined, not refuted") {
    result const r = decide_one("vars k : real\nholds area: heronf(sqrt(k),1,1) == sqrt(sqrt((k*(4-k))^2))/4\n");
    CHECK(r.got != verdict::refuted);
  }
  SECTION("a difference that is 0 but not normal()ised to it is not a counterexample") {
    result const r = decide_one("vars k : real\nholds pythagoras: (cos(k)^2 + sin(k)^2 - 1)*1e45 == 0\n");
    CHECK(r.got != verdict::refuted);
    CHECK(r.got != verdict::conditional);
  }
  SECTION("a condition solved by a real root of higher degree: k^3 = 2 at 2^(1/3), where k^2 is not 2") {
    result const r = decide_one("vars k : real\nholds cubic: k^2 == 2 given k^3 == 2\n");
    CHECK(r.got == verdict::refuted);
    CHECK_FALSE(r.ok());
  }
  SECTION("no real point found is not no real point: numeric, never error, and never proved") {
    // k^5 - k - 1 has one real root, about 1.1673, which no radical expresses.
    result const r = decide_one("vars k : real\nholds quintic: k == 1 given k^5 - k - 1 == 0\n");
    CHECK(r.got == verdict::numeric);
  }
}

TEST_CASE("several conditions: `given P == Q and R == S`", "[proofs][soundness][given]") {
  result const both = decide_one("vars U V : quat\nholds eq: U == V given U(0) == V(0) and [U(1) U(2) U(3)] == [V(1) V(2) V(3)]\n");
  CHECK(both.got == verdict::proved);
  CHECK(both.trials.run == 300);  // each trial solved onto both equations
  // Two of the four components agreeing does not make the quaternions equal: refuted exactly on both equations.
  result const two = decide_one("vars U V : quat\nholds eq: U == V given U(0) == V(0) and U(1) == V(1)\n");
  CHECK(two.got == verdict::refuted);
  REQUIRE(two.counter);
  auto const u = input_of(*two.counter, "U"), v = input_of(*two.counter, "V");
  CHECK(u[0] == v[0]);
  CHECK(u[1] == v[1]);
  SECTION("a missing condition after 'and' is a syntax error at its place") {
    CHECK_THROWS_MATCHES(parse_suite(std::make_shared<lang::source_file>(lang::source_file{
                             "t.mcv", "suite t\nvars U : quat\nholds a: U == U given U(0) == 0 and\n"})),
                         mathc::error, mathc::test::is_error(mathc::error_kind::syntax));
  }
}

TEST_CASE("exact values decide signs and zeros exactly, not in doubles", "[proofs][soundness][exact]") {
  struct example {
    const char* vars;
    const char* statement;
  };
  // Each is true wherever it is defined; each was refuted at a point where rounding decided a sign or a zero:
  // -1e-400 taken for -0.0 under a root, a negative heronf radicand within a tolerance, a condition "met" by a
  // component of 39.6 beside one of 1e120, a discriminant of about -3 read as positive, sqrt(8)/2 - sqrt(2)
  // not seen to be a zero denominator.
  for (const example& e : {
           example{"k : real", "sqrt(k - 1e-200*1e-200)*1e200 == sqrt(sqrt((k - 1e-200*1e-200)^2))*1e200"},
           example{"k : real", "heronf(sqrt(k),1,1) == sqrt(sqrt((k*(4-k))^2))/4 given (k-1)*(k - 4 - 1e-50) == 0"},
           example{"k : real", "k == 1 given [(k-1)*(sqrt(k) + 2*sqrt(2)) 1e120] == [0 1e120]"},
           example{"a b c : real", "c == 0 given [a^2 c*(b^2 - 1e20*a + 1.414213562373095e20 + 4880 + 0.2)] == [2 0]"},
           example{"a b c : real", "(a^2-2)/(a - sqrt(2)) == a + sqrt(2) + c given [a^2 c*(sqrt(b^2)+1)] == [2 0]"},
       }) {
    CAPTURE(e.statement);
    result const r = decide_one(std::string("vars ") + e.vars + "\nholds true_one: " + e.statement + "\n");
    CHECK(r.got != verdict::refuted);
    CHECK(r.got != verdict::conditional);
  }
  SECTION("a factor that is 0 only where a denominator is, is not a condition") {
    result const r = decide_one("vars a b : real\nfails m: (a^2-2)*b/(a-sqrt(2))/(a+sqrt(2)) == 0\n");
    CHECK(r.got == verdict::conditional);
    CHECK(r.condition == std::optional<std::string>("b"));
  }
  SECTION("a small difference that is exactly not 0 is a counterexample") {
    CHECK(decide_one("vars k : real\nfails m: k*1e200 + sqrt(2) == k*1e200\n").got == verdict::refuted);
  }
}

TEST_CASE("constants of undecided sign: no value is made up", "[proofs][soundness][exact]") {
  // y = (sqrt(2)-1)^200, written twice: 2*(3-2*sqrt(2))^100 - (sqrt(2)-1)^200 is y too, but normal() expands it
  // into terms near 1e76 whose difference 60 digits cannot see. Its imaginary part once counted as 0.
  std::string const y2 = "(2*(3-2*sqrt(2))^100 - (sqrt(2)-1)^200)";
  for (const std::string& statement :
       {"k*sqrt(1 + " + y2 + "*1i)^2 == k*(1 + (sqrt(2)-1)^200*1i)",
        "k/(1 + " + y2 + "*1i) * (1 + (sqrt(2)-1)^200*1i) == k",
        std::string("k/(1 + (sqrt(2)-1)^400) == k/(1 + (sqrt(2)-1)^400)")}) {
    CAPTURE(statement);
    result const r = decide_one("vars k : real\nholds true_one: " + statement + "\n");
    CHECK((r.got == verdict::proved || r.got == verdict::numeric));
  }
  SECTION("a negative radicand of either spelling is undefined") {
    result const r = decide_one("vars k : real\nholds m: k*sqrt((sqrt(2)-1)^200 - 2*(3-2*sqrt(2))^100)^2 == -k*(sqrt(2)-1)^200\n");
    CHECK(r.got == verdict::error);
  }
  SECTION("the sides of each equation after 'and' must have one shape") {
    result const r = decide_one("vars U : quat\nholds m: U(1) == 1 given U == 0 and 1 == [1 1 1 1]\n");
    CHECK(r.got == verdict::error);
    REQUIRE(r.failure);
    CHECK(r.failure->what == failure::kind::evaluation);
    CHECK_THAT(r.failure->detail, Catch::Contains("shape"));  // the evaluator's message
  }
  SECTION("trials on several equations stay on all of them") {
    result const r = decide_one("vars U : quat\nholds m: U(0) == 2 given U(0) == U(1) and U(0) + U(1) == 4\n");
    CHECK(r.got == verdict::proved);
  }
}

TEST_CASE("the second check finds what a false proof would hide", "[proofs][soundness][check]") {
  auto identity_of = [](const std::string& body) {
    return parse_suite(std::make_shared<lang::source_file>(lang::source_file{"t.mcv", "suite t\n" + body}));
  };
  suite const true_one = identity_of("vars U V : quat\nholds t: U*V == (x0*V)^(U*x0)\n");
  exact_check const t = check_exactly(true_one.identities[0], false);
  CHECK(t.points == 3);
  CHECK_FALSE(t.counter);
  // Were either of these ever proved, the check would turn the proof into an error naming this point.
  suite const false_one = identity_of("vars U : quat\nholds f: U*x0 == U + 1e-12*x0\n");
  exact_check const f = check_exactly(false_one.identities[0], false);
  REQUIRE(f.counter);
  CHECK(f.counter->exact);
  suite const off_branch = identity_of("vars U : quat\nholds g: U*x0 == U given U(3)*U(2) == 0\n");
  exact_check const g = check_exactly(off_branch.identities[0], true);
  REQUIRE(g.counter);  // on the branch U2 = 0 that a solved U3 = 0/U2 misses
  CHECK(input_of(*g.counter, "U")[2] == 0.0);
  // A proof that did not use its condition is checked off it: at random integer points, almost none on U(3) == 0.
  suite const unused = identity_of("vars U : quat\nholds u: U + U == 2*U given U(3) == 0\n");
  exact_check const anywhere = check_exactly(unused.identities[0], false);
  CHECK(anywhere.points == 3);
  CHECK_FALSE(anywhere.counter);
  suite const false_off = identity_of("vars U : quat\nholds w: U*x0 == U given U(3) == 0\n");
  exact_check const w = check_exactly(false_off.identities[0], false);
  REQUIRE(w.counter);  // the condition is what makes it true: a proof without it would be unsound
  CHECK(input_of(*w.counter, "U")[3] != 0.0);
}

TEST_CASE("a proof that holds without its condition is checked without it", "[proofs][soundness][check]") {
  // cinv(cinv(V)) == cos(cinv(U)): its exact points are cosines of algebraic numbers, which took seconds to certify.
  result const r = decide_one("vars U V : quat\nmode dual\nholds t: V == V given cinv(cinv(V)) == cos(cinv(U))\n");
  CHECK(r.got == verdict::proved);
  const auto* check = r.find_step<step::checked>();
  REQUIRE(check);
  CHECK(check->points == 3);
  CHECK_FALSE(check->on_condition);
  // One that needs its condition is still checked on it.
  result const on = decide_one("vars U : quat\nholds p: U*x0 == U given U(3) == 0\n");
  CHECK(on.got == verdict::proved);
  REQUIRE(on.find_step<step::checked>());
  CHECK(on.find_step<step::checked>()->on_condition);
}
