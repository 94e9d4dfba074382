// SPDX-License-Identifier: GPL-2.0-or-later
// tests/proofs/judge_test.cpp: the last stage alone, on hand-made evidence and proofs: only an exact
// counterexample refutes, only a checked proof proves, and the two disagreeing is an error.
#include "proofs/judge/judge.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

using namespace mathc;
using namespace mathc::proofs;

namespace {

suite one_identity(const std::string& line) {
  auto file = std::make_shared<lang::source_file>(lang::source_file{"t.mcv", "suite t\nvars U : quat\n" + line + "\n"});
  return parse_suite(file);
}

numeric_evidence trials(std::size_t n) {
  numeric_evidence ev;
  ev.trials.run = n;
  return ev;
}

counterexample exact_counter() {
  return counterexample{{{"U", false, {{0, 0}, {0, 0}, {0, 0}, {1, 0}}, {}}}, {}, {"0", "0", "0", "2"}, true, "U=0,0,0,1", {}};
}

proof with(proof::status s) {
  proof p;
  p.outcome = s;
  return p;
}

}  // namespace

TEST_CASE("judge: the verdict from the evidence and the proof", "[proofs][judge]") {
  suite const s = one_identity("holds i: U == U");
  const identity& id = s.identities[0];
  run_options const options;

  SECTION("a proof and no counterexample: proved") {
    CHECK(judge(id, options, trials(100), with(proof::status::zero), std::nullopt, 0).got == verdict::proved);
  }
  SECTION("a proof and an exact counterexample disagree: an error, never a verdict") {
    numeric_evidence ev = trials(100);
    ev.counter = exact_counter();
    result const r = judge(id, options, ev, with(proof::status::zero), std::nullopt, 0);
    CHECK(r.got == verdict::error);
    REQUIRE(r.failure);
    CHECK(r.failure->what == failure::kind::proof_contradicted);
  }
  SECTION("a residual that is not 0 and an exact counterexample: refuted") {
    numeric_evidence ev = trials(100);
    ev.counter = exact_counter();
    CHECK(judge(id, options, ev, with(proof::status::nonzero), std::nullopt, 0).got == verdict::refuted);
  }
  SECTION("a condition and a counterexample off it: conditional") {
    numeric_evidence ev = trials(100);
    ev.counter = exact_counter();
    proof p = with(proof::status::nonzero);
    p.condition_factors.push_back({"U3", 1, ""});
    result const r = judge(id, options, ev, p, std::nullopt, 0);
    CHECK(r.got == verdict::conditional);
    CHECK(r.condition == std::optional<std::string>("U3"));
  }
  SECTION("a proof that errs makes the verdict an error whatever the trials say") {
    proof p = with(proof::status::error);
    p.failure = failure{failure::kind::unsound_proof, {}, {}};
    p.counter = exact_counter();
    result const r = judge(id, options, trials(100), p, std::nullopt, 0);
    CHECK(r.got == verdict::error);
    CHECK(r.failure == p.failure);
    REQUIRE(r.counter);  // the point the check found, for the report
    CHECK(r.counter->difference == exact_counter().difference);
  }
  SECTION("undefined at every input, and no proof: an error") {
    numeric_evidence ev = trials(0);
    ev.trials.skipped = 1000;
    ev.trials.skip_reason = "division by zero";
    result const r = judge(id, options, ev, with(proof::status::unknown), std::nullopt, 0);
    CHECK(r.got == verdict::error);
    REQUIRE(r.failure);
    CHECK(r.failure->what == failure::kind::undefined_everywhere);
    CHECK(r.trials.skip_reason == "division by zero");
  }
  SECTION("no proof finished: exact random points are the second opinion, and the verdict is numeric") {
    random_evaluation const points{std::nullopt, exact_points{8, 1000, false, 2}};
    result const r = judge(id, options, trials(100), std::nullopt, points, 0);
    CHECK(r.got == verdict::numeric);
    CHECK(r.how == method::exact_points);
    REQUIRE(r.points);
    CHECK(r.points->points == 8);
    CHECK(r.points->set_size() == 2001);
    CHECK(r.points->error_probability() == Approx(std::pow(2.0 / 2001, 8)));
  }
  SECTION("a bound of degree 0 is taken as 1, and a bound never exceeds 1") {
    CHECK(exact_points{8, 1000, false, 0}.error_probability() == Approx(std::pow(1.0 / 2001, 8)));
    CHECK(exact_points{1, 1, false, 50}.error_probability() == 1.0);
    CHECK_FALSE(exact_points{8, 1000, false, std::nullopt}.error_probability());
  }
  SECTION("no proof finished, and an exact random point differs: refuted") {
    random_evaluation const points{exact_counter(), exact_points{3, 1000, false, std::nullopt}};
    CHECK(judge(id, options, trials(100), std::nullopt, points, 0).got == verdict::refuted);
  }
  SECTION("a residual not shown 0, and exact random points find where: refuted") {
    random_evaluation const points{exact_counter(), exact_points{1, 3, false, std::nullopt}};
    CHECK(judge(id, options, trials(100), with(proof::status::unknown), points, 0).got == verdict::refuted);
    CHECK(judge(id, options, trials(100), with(proof::status::unknown), std::nullopt, 0).got == verdict::numeric);
  }
}
