// SPDX-License-Identifier: GPL-2.0-or-later
// tests/proofs/engine_test.cpp: the verdict engine on small suites: verdicts, the shrinker, the exact re-check,
// the tolerance, conditions, `given`, replay, --jobs determinism and the timeout.
#include "core/lang/diagnostic.hpp"
#include "proofs/exact/exact.hpp"
#include "proofs/prove/prove.hpp"
#include "proofs/run/runner.hpp"
#include "proofs/gather/shrink.hpp"
#include "proofs/gather/random.hpp"
#include "proofs/gather/trial.hpp"

#include <catch2/catch.hpp>

#include <cmath>

#include <memory>

using namespace mathc;
using namespace mathc::proofs;

namespace {

suite make_suite(const std::string& text) {
  return parse_suite(std::make_shared<lang::source_file>(lang::source_file{"test.mcv", text}));
}

/// Decides the single identity of `text`, a suite body after `suite t`.
result decide_one(const std::string& body, std::size_t trials = 300) {
  suite const s = make_suite("suite t\n" + body);
  REQUIRE(s.identities.size() == 1);
  run_options options;
  options.trials = trials;
  return decide(s.identities[0], options);
}

std::vector<std::complex<double>> quat(double a, double b, double c, double d) { return {a, b, c, d}; }

}  // namespace

TEST_CASE("a true identity is proved, with its trials", "[proofs][engine]") {
  result const r = decide_one("vars U V : quat\nholds transform: U*V == (x0*V)^(U*x0)\n");
  CHECK(r.got == verdict::proved);
  CHECK(r.trials.run == 300);
  CHECK(r.trials.max_error < 1e-14);
  CHECK_FALSE(r.counter);
}

TEST_CASE("a false identity is refuted with a shrunk, exactly checked counterexample", "[proofs][engine][shrink]") {
  result const r = decide_one("vars U V S : quat\nfails associative: U*(V*S) == (U*V)*S\n");
  CHECK(r.got == verdict::refuted);
  REQUIRE(r.counter);
  CHECK(r.counter->exact);
  // Shrunk to single unit components: U, V and S are each one of ±i, ±j, ±k or ±1.
  for (const auto& input : r.counter->inputs) {
    int nonzero = 0;
    for (auto z : input.components) {
      CHECK((z == 0.0 || std::abs(z) == 1.0));
      nonzero += z != 0.0;
    }
    CHECK(nonzero <= 1);
  }
  CHECK(r.counter->difference.size() == 4);
  CHECK_FALSE(r.residual.empty());
  CHECK_FALSE(r.condition);
}

TEST_CASE("the smallest refutation is a small integer point that refutes exactly", "[proofs][shrink]") {
  suite const s = make_suite("suite t\nvars U : quat\nfails one_sign: U*x0 == U\n");
  const identity& id = s.identities[0];
  point const found{{"U", false, quat(0.37, -2.5, 13.25, -0.015), {}}};
  exact_result const e = exact_at(id, found);
  REQUIRE_FALSE(e.zero);
  std::optional<refutation> const small = smallest_refutation(id, {}, refutation{found, e});
  REQUIRE(small);
  // U*x0 flips the sign of U3 alone: the simplest point with U3 != 0, positive before negative.
  CHECK(small->at[0].components == quat(0, 0, 0, 1));
  CHECK_FALSE(exact_at(id, small->at).zero);
}

TEST_CASE("a condition is the factor whose vanishing makes it hold", "[proofs][engine][condition]") {
  result const r = decide_one("vars U : quat\nfails cinv_right: U*cinv(U) == x0\n");
  CHECK(r.got == verdict::conditional);
  REQUIRE(r.condition);
  CHECK(*r.condition == "U3");
  REQUIRE(r.counter);
  CHECK(r.counter->exact);
  SECTION("and a sum of squares is not a condition") {
    // qinv(U)^U - 2*x0 is x0 - 2*x0 = -x0 wherever it is defined: no condition, only 1/sumsq(U) around.
    result const s = decide_one("vars U : quat\nfails off_by_one: qinv(U)^U == 2*x0\n");
    CHECK(s.got == verdict::refuted);
    CHECK_FALSE(s.condition);
  }
  SECTION("recognised as a difference of norms") {
    result const s = decide_one(
        "vars A1 A2 B1 B2 : quat\nlet C1 = A1^B1 + A2^B2\nlet C2 = A2^B1 - A1^B2\nlet X = qinv(A1°^A2 + A2°^A1)\n"
        "fails b1: X^(A2°^C1 + A1°^C2) == B1\n");
    CHECK(s.got == verdict::conditional);
    REQUIRE(s.condition);
    // The condition in full, as `expand` prints the polynomial; the reading is for the text report.
    CHECK(*s.condition == "A10^2+A11^2+A12^2+A13^2-A20^2-A21^2-A22^2-A23^2");
    REQUIRE(s.condition_factors.size() == 1);
    CHECK(s.condition_factors[0].terms == 8);
    CHECK(s.condition_factors[0].reading == "sumsq(A1) - sumsq(A2)");
  }
}

TEST_CASE("given: proved where the condition holds, trials drawn on it", "[proofs][engine][given]") {
  result const r = decide_one("vars Bn : quat\nholds planar: Bn*x0 == Bn given Bn(3) == 0\n");
  CHECK(r.got == verdict::proved);
  CHECK(r.trials.run == 300);  // every trial was moved onto Bn(3) = 0, so none failed
  CHECK_FALSE(r.counter);
  result const q = decide_one("vars A : cquat\nholds left: qinv(A)^A == x0 given sumsq(real(A)) == sumsq(imag(A))\n");
  CHECK(q.got == verdict::proved);
  SECTION("a condition that does not help is refuted on it") {
    result const s = decide_one("vars U : quat\nfails wrong: U*x0 == U given U(0) == 0\n");
    CHECK(s.got == verdict::refuted);
  }
}

TEST_CASE("rounding never refutes a true identity: failures are re-checked exactly", "[proofs][exact]") {
  // (U + 1e17) - 1e17 loses U's scalar part in doubles; exactly it is U.
  suite const s = make_suite("suite t\nvars U : quat\nholds cancel: (U + [1e17 0 0 0]) - [1e17 0 0 0] == U\n");
  const identity& id = s.identities[0];
  point const p{{"U", false, quat(0.3, 1, 2, 3), {}}};
  CHECK(check_at(id, p).outcome == check::fails);
  exact_result const e = exact_at(id, p);
  CHECK(e.defined);
  CHECK(e.zero);
  run_options options;
  options.trials = 200;
  result const r = decide(id, options);
  CHECK(r.got == verdict::proved);
  CHECK_FALSE(r.counter);
}

TEST_CASE("the tolerance scales with the values compared", "[proofs][trial]") {
  suite const s = make_suite(
      "suite t\nvars U : quat\nholds inv: qinv(U)^U == x0\nfails tiny: U == U + [1e-6 0 0 0]\n");
  point const big{{"U", false, quat(1e150, -3e149, 2e150, 1e149), {}}};
  point const small{{"U", false, quat(1e-150, -3e-149, 2e-150, 1e-149), {}}};
  CHECK(check_at(s.identities[0], big).outcome == check::holds);
  CHECK(check_at(s.identities[0], small).outcome == check::holds);
  // A difference of 1e-6 against values of size 1 is a failure, not rounding.
  CHECK(check_at(s.identities[1], point{{"U", false, quat(1, 0, 0, 0), {}}}).outcome == check::fails);
}

TEST_CASE("undefined inputs are skipped and counted; undefined everywhere is an error", "[proofs][engine]") {
  result const r = decide_one("vars U : quat\nholds inv: qinv(U)^U == x0\n", 1000);
  CHECK(r.got == verdict::proved);
  CHECK(r.trials.skipped > 0);  // zero quaternions are drawn on purpose
  CHECK_THAT(r.trials.skip_reason, Catch::Contains("is not invertible"));  // the evaluator's reason
  result const e = decide_one("vars U : quat\nholds never: U/0 == U\n");
  CHECK(e.got == verdict::error);
}

TEST_CASE("a replay token goes straight to its inputs", "[proofs][engine][replay]") {
  result const r = decide_one("vars U V S : quat\nfails associative: U*(V*S) == (U*V)*S\n");
  REQUIRE(r.counter);
  suite const s = make_suite("suite t\nvars U V S : quat\nfails associative: U*(V*S) == (U*V)*S\n");
  run_options options;
  options.replay = r.counter->replay;
  result const again = decide(s.identities[0], options);
  CHECK(again.got == verdict::refuted);
  CHECK(again.trials.run == 1);
  CHECK(again.how == method::replay);
  REQUIRE(again.counter);
  CHECK(again.counter->difference == r.counter->difference);
  options.replay = "U=1,2";
  CHECK(decide(s.identities[0], options).got == verdict::error);
}

TEST_CASE("a replay is exact, names its inputs and is never moved onto the condition", "[proofs][engine][replay]") {
  suite const s = make_suite("suite t\nvars U V : quat\nlet bad = U/(0.1*3 - 0.3)\n"
                             "fails comm: U^V == V^U\nfails unit: U(2) == 0 given sumsq(U) == 1\n");
  run_options options;
  // Where it holds: the inputs evaluated are named, and the `let` it does not use, singular exactly (0.1*3 is
  // 3/10) but finite in doubles, is not evaluated.
  options.replay = "U=1,0,0,0;V=0,0,1,0";
  result const holds = decide(s.identities[0], options);
  CHECK(holds.got == verdict::numeric);
  CHECK(holds.trials.run == 1);
  CHECK(holds.trials.skipped == 0);
  CHECK(holds.trials.replayed == "U=1,0,0,0;V=0,0,1,0");
  // Off the condition: said, not moved onto it.
  options.replay = "U=0,0,2,0";
  result const off = decide(s.identities[1], options);
  CHECK(off.got == verdict::error);
  REQUIRE(off.failure);
  CHECK_THAT(off.failure->detail, Catch::Contains("U=0,0,2,0 are not on the condition `sumsq(U) == 1`"));
  options.replay = "U=0,0,1,0";
  result const on = decide(s.identities[1], options);
  CHECK(on.got == verdict::refuted);
  REQUIRE(on.counter);
  CHECK(on.counter->inputs[0].components == quat(0, 0, 1, 0));
}

TEST_CASE("counterexamples are the simplest points that refute, whatever the kind of identity", "[proofs][engine][shrink]") {
  auto counter = [](const std::string& body) {
    result const r = decide_one(body);
    INFO(body);
    REQUIRE(r.counter);
    CHECK(r.counter->exact);
    return r.counter->inputs;
  };
  SECTION("near-miss constants, which doubles barely see") {
    CHECK(counter("vars U : quat\nholds factor: U*1.000001 == U\n")[0].components == quat(1, 0, 0, 0));
    CHECK(counter("vars U : quat\nholds offset: sumsq(U) + 1e-12 == sumsq(U)\n")[0].components == quat(0, 0, 0, 0));
    // 1e-20 is below what doubles see: the simplest points are checked exactly.
    CHECK(counter("vars U : quat\nholds offset: U(1) + 1e-20 == U(1)\n")[0].components == quat(0, 0, 0, 0));
  }
  SECTION("on a given condition: its simplest points, not the trial's moved onto it") {
    CHECK(counter("vars U : quat\nholds unit: U(2) == 0 given sumsq(U) == 1\n")[0].components == quat(0, 0, 1, 0));
    auto const line = counter("vars U V : quat\nholds comm: U^V == V^U given U(1) == V(2)\n");
    REQUIRE(line.size() == 2);
    CHECK(line[0].components[1] == line[1].components[2]);
    for (const auto& v : line)
      for (auto z : v.components) CHECK((z == 0.0 || std::abs(z) == 1.0));
  }
  SECTION("a singular let that the identity does not use") {
    auto const c = counter("vars U V : quat\nlet bad = U/(0.1*3 - 0.3)\nholds comm: U^V == V^U\n");
    CHECK(c[0].components == quat(0, 1, 0, 0));
    CHECK(c[1].components == quat(0, 0, 1, 0));
  }
  SECTION("complex quaternions in both modes") {
    auto const c = counter("vars A : cquat\nmode dual\nholds inv: A^qinv(A) == x0 + 1e-12*x0\n");
    CHECK(c[0].components == std::vector<std::complex<double>>{1, 0, 0, 0});
  }
}

TEST_CASE("a batch of trials marks the undefined ones and agrees with each trial alone", "[proofs][engine]") {
  suite const s = make_suite("suite t\nvars U : quat\nvars k : real\nholds h: qinv(U)^U + sqrt(k)*x0 == x0 + sqrt(k)*x0\n");
  const identity& id = s.identities[0];
  std::vector<point> points;
  for (double u : {0.0, 1.0, -2.0})
    for (double k : {4.0, -1.0, 0.0}) points.push_back({{"U", false, quat(u, 0, u / 2, 0), {}}, {"k", false, {k}, {}}});
  std::vector<point_check> const batch = check_points(id, points);
  REQUIRE(batch.size() == points.size());
  for (std::size_t t = 0; t < points.size(); ++t) {
    point_check const alone = check_at(id, points[t]);
    INFO("point " << t);
    CHECK(batch[t].outcome == alone.outcome);
    CHECK(batch[t].reason == alone.reason);
    CHECK(batch[t].error == alone.error);
  }
  CHECK(batch[0].outcome == check::undefined);  // U = 0: not invertible
  CHECK_THAT(batch[0].reason, Catch::Contains("is not invertible"));
  CHECK(batch[3].outcome == check::holds);      // U = [1 0 0.5 0], k = 4
  CHECK(batch[4].outcome == check::undefined);  // k = -1
  CHECK_THAT(batch[4].reason, Catch::Contains("sqrt: -1 is negative"));
}

TEST_CASE("errors that do not depend on the inputs", "[proofs][engine]") {
  result const shape = decide_one("vars U : quat\nholds shapes: U == [1 2 3]\n");
  CHECK(shape.got == verdict::error);
  REQUIRE(shape.failure);
  CHECK(shape.failure->what == failure::kind::evaluation);
  CHECK_THAT(shape.failure->detail, Catch::Contains("different shapes: 1x4 and 1x3"));  // the evaluator's message
  CHECK(shape.how == method::none);
  result const undefined = decide_one("vars U : quat\nholds name: U == W\n");
  CHECK(undefined.got == verdict::error);
  REQUIRE(undefined.failure);
  CHECK_THAT(undefined.failure->detail, Catch::Contains("undefined name 'W'"));
}

TEST_CASE("the number of jobs does not change the results", "[proofs][runner]") {
  suite const s = make_suite(
      "suite t\nvars U V S : quat\nholds transform: U*V == (x0*V)^(U*x0)\nfails associative: U*(V*S) == (U*V)*S\n"
      "fails cinv_right: U*cinv(U) == x0\nholds inv: qinv(U)^U == x0\nfails commutes: U^V == V^U\n");
  std::vector<const identity*> ids;
  for (const auto& id : s.identities) ids.push_back(&id);
  run_options one;
  one.trials = 200;
  run_options two = one;
  two.jobs = 3;
  std::vector<result> const a = run(ids, one), b = run(ids, two);
  REQUIRE(a.size() == b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    CAPTURE(a[k].name);
    CHECK(a[k].got == b[k].got);
    CHECK(a[k].trials == b[k].trials);
    CHECK(a[k].trials.max_error == b[k].trials.max_error);
    CHECK(a[k].condition == b[k].condition);
    CHECK(a[k].counter.has_value() == b[k].counter.has_value());
    if (a[k].counter && b[k].counter) CHECK(a[k].counter->replay == b[k].counter->replay);
  }
}

TEST_CASE("an expansion too large is stopped at --max-terms: exact random points decide, with their error bound",
          "[proofs][runner][method]") {
  // A^B^...^L == A^(B^(...^L)), 12 quaternions: 4^11 terms a component, hours of expansion; microseconds exactly.
  // FLINT's expansion stops when a product passes 100000 terms.
  std::string names, left, right = "L";
  for (char c = 'A'; c <= 'L'; ++c) {
    names += std::string(names.empty() ? "" : " ") + c;
    left += std::string(left.empty() ? "" : "^") + c;
  }
  for (char c = 'K'; c >= 'A'; --c) right = std::string(1, c) + "^(" + right + ")";
  suite const s = make_suite("suite t\nvars " + names + " : quat\nholds chain: " + left + " == " + right +
                             "\nfails swapped: " + left + " == B^A^C^D^E^F^G^H^I^J^K^L\n");
  run_options options;
  options.trials = 50;
  result const chain = decide(s.identities[0], options);
  CHECK(chain.got == verdict::numeric);  // never proved: no proof was tried
  CHECK(chain.how == method::exact_points);
  REQUIRE(chain.points);
  CHECK(chain.points->points == 8);
  CHECK(chain.points->range == 1000);
  CHECK(chain.points->degree == 12u);  // 12 quaternions, each of degree 1
  CHECK(chain.points->error_probability() == Approx(std::pow(12.0 / 2001, 8)));
  auto const* declined = chain.find_step<step::declined>();
  REQUIRE(declined);
  CHECK(declined->why == step::declined::reason::too_large);
  CHECK(declined->max_terms == 100000);
  REQUIRE(declined->estimated_terms);
  CHECK(*declined->estimated_terms == Approx(8.39e6).epsilon(0.01));
  CHECK(decide(s.identities[1], options).got == verdict::refuted);
}

TEST_CASE("a symbolic proof that runs too long is stopped, the numeric evidence kept", "[proofs][runner][timeout]") {
  // Eight nested complex products: instant in doubles, a very large expansion symbolically.
  suite const s = make_suite(
      "suite t\nvars A B C : cquat\nmode dual\n"
      "holds big: sumsq(qinv(A^B^C^A^B^C^A^B)^(A^B^C^A^B^C^A^B)) == 1\n");
  run_options options;
  options.trials = 50;
  options.timeout = 1;  // room for the trials and exact points under a sanitizer on a busy machine; the proof takes far longer
  options.max_terms = 1e300;  // expand whatever the estimate
  std::vector<result> const r = run({&s.identities[0]}, options);
  CHECK(r[0].got == verdict::numeric);
  CHECK(r[0].trials.run > 0);
  CHECK(r[0].limit);
  CHECK(r[0].find_step<step::stopped>());
  // The second opinion: exact values at random points, with the Schwartz-Zippel bound.
  CHECK(r[0].how == method::exact_points);
  REQUIRE(r[0].points);
  CHECK(r[0].points->range == 3200);
  CHECK(r[0].points->degree == 64u);
  CHECK(r[0].points->set_size() == 6401);
}

TEST_CASE("suite syntax errors carry their place", "[proofs][suite]") {
  auto rendered = [](const std::string& text) {
    lang::source_file const file{"bad.mcv", text};
    try {
      parse_suite(std::make_shared<lang::source_file>(file));
    } catch (const mathc::error& e) {
      return lang::render(file, e);
    }
    return std::string("no error");
  };
  CHECK(rendered("suite t\nvars U : quaternion\n") ==
        "bad.mcv:2:10: error: unknown variable kind 'quaternion' (expected real, complex, quat or cquat); did you mean 'quat'?\n"
        "vars U : quaternion\n         ^~~~~~~~~~\n");
  CHECK(rendered("suite t\nvars x : quat\n") ==
        "bad.mcv:2:6: error: a quat named 'x' would have a component x0, which is a built-in name (the constant "
        "[1 0 0 0])\nvars x : quat\n     ^\n");
  CHECK(rendered("suite t\nvars U : quat\nholds inv_right: U^qinv(U == x0\n") ==
        "bad.mcv:3:27: error: expected ')' to close '(', got '=='\nholds inv_right: U^qinv(U == x0\n"
        "                          ^~\n");
  CHECK(rendered("suite t\nholds a: 1 == 1\nholds a: 2 == 2\n") ==
        "bad.mcv:3:7: error: a second identity named 'a'\nholds a: 2 == 2\n      ^\n");
  CHECK(rendered("vars U : quat\n") ==
        "bad.mcv:1:1: error: expected 'suite NAME' first, got 'vars'\nvars U : quat\n^~~~\n");
  CHECK(rendered("suite t\nholds a: 1 + 1\n") ==
        "bad.mcv:2:10: error: expected an identity 'LHS == RHS', got no '=='\nholds a: 1 + 1\n         ^~~~~\n");
}

TEST_CASE("normal deviates: the polar method from the generator's own uniforms", "[proofs][random]") {
  xoshiro256 rng(7), replay(7);
  normal_deviates normal;
  // By hand: the first pair of uniforms inside the unit disc, scaled by sqrt(-2 ln r2 / r2); y's deviate first.
  double x, y, r2;
  do {
    x = 2 * replay.uniform() - 1;
    y = 2 * replay.uniform() - 1;
    r2 = x * x + y * y;
  } while (r2 > 1 || r2 == 0);
  double const scale = std::sqrt(-2 * std::log(r2) / r2);
  CHECK(normal(rng) == y * scale);
  CHECK(normal(rng) == x * scale);  // the pair's second, kept: no uniform drawn
  CHECK(rng() == replay());
  double sum = 0, squares = 0;
  int const n = 200000;
  for (int i = 0; i < n; ++i) {
    double const z = normal(rng);
    sum += z;
    squares += z * z;
  }
  CHECK(std::abs(sum / n) < 0.01);  // the standard error of the mean is 0.0022
  CHECK(std::abs(squares / n - 1) < 0.02);
}
