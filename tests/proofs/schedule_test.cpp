// SPDX-License-Identifier: GPL-2.0-or-later
// tests/proofs/schedule_test.cpp: the runner's decisions driven without a process: what a free worker is given,
// with what budget, and what an identity's result is after its worker finished, broke a limit or died; and the
// messages between them, read back whole.
#include "proofs/judge/judge.hpp"
#include "proofs/run/schedule.hpp"
#include "proofs/run/wire.hpp"

#include "core/lang/error.hpp"

#include <catch2/catch.hpp>

#include <memory>

using namespace mathc;
using namespace mathc::proofs;

namespace {

/// `p` proved, `q` refuted as expected, `g` with a `given` condition.
suite three() {
  std::string const text =
      "suite t\nvars U V : quat\nholds p: U == U\nfails q: U^V == V^U\nholds g: U == U given sumsq(U) == 1\n";
  return parse_suite(std::make_shared<lang::source_file>(lang::source_file{"t.mcv", text}));
}

result decided(const identity& id, verdict v, double seconds = 1) {
  result r = failed(id, {}, seconds);
  r.failure.reset();
  r.got = v;
  return r;
}

}  // namespace

TEST_CASE("schedule: identities in order, a quarter of --timeout kept for a follow-up", "[proofs][schedule]") {
  suite const s = three();
  std::vector<const identity*> const ids{&s.identities[0], &s.identities[1], &s.identities[2]};
  run_options options;
  options.timeout = 8;
  std::vector<std::size_t> progress;
  schedule plan(ids, options, [&](std::size_t done, std::size_t total, const result&) {
    CHECK(total == 3);
    progress.push_back(done);
  });
  CHECK(plan.waiting() == 3);
  auto const a = plan.next(), b = plan.next(), c = plan.next();
  REQUIRE((a && b && c));
  CHECK(a->request == request{0, stages::all});
  CHECK(a->budget == 6);  // 3/4 of 8 s: the rest is for exact random points if the proof runs out of time
  CHECK(c->request.index == 2);
  CHECK(c->budget == 8);  // with `given`, nothing follows a proof that stops
  CHECK_FALSE(plan.next());
  CHECK(plan.waiting() == 0);

  SECTION("a worker that could not take its work gives it back, to be given out first") {
    plan.give_back(*b);
    CHECK(plan.waiting() == 1);
    auto const again = plan.next();
    REQUIRE(again);
    CHECK(again->request == b->request);
  }
  SECTION("final replies are the results, in the identities' order") {
    plan.finished(*c, decided(*ids[2], verdict::proved), 1);
    plan.finished(*a, decided(*ids[0], verdict::proved), 1);
    CHECK_FALSE(plan.over());
    plan.finished(*b, decided(*ids[1], verdict::refuted), 1);
    CHECK(plan.over());
    CHECK(progress == std::vector<std::size_t>{1, 2, 3});
    std::vector<result> const rs = std::move(plan).results();
    REQUIRE(rs.size() == 3);
    CHECK(rs[0].name == "p");
    CHECK(rs[2].name == "g");
  }
  SECTION("a proof that breaks a limit after the trials is followed by exact random points in what is left") {
    result provisional = decided(*ids[0], verdict::numeric, 6.5);
    plan.stopped(*a, provisional, "timed out after 6 s", true, 6.5);
    CHECK(progress.empty());  // not final yet
    CHECK(plan.waiting() == 1);
    auto const follow = plan.next();
    REQUIRE(follow);
    CHECK(follow->request == request{0, stages::without_proof});
    CHECK(follow->budget == Approx(1.5));
    SECTION("its final reply says what stopped the proof, with both workers' time") {
      plan.finished(*follow, decided(*ids[0], verdict::numeric, 0.25), 0.5);
      std::vector<result> const rs = std::move(plan).results();
      REQUIRE(rs.size() == 1);
      CHECK(rs[0].limit == std::optional<std::string>("timed out after 6 s"));
      REQUIRE_FALSE(rs[0].steps.empty());
      CHECK(rs[0].steps[0] == proof_step(step::stopped{"timed out after 6 s"}));
      CHECK(rs[0].seconds == Approx(7));
    }
    SECTION("a follow-up that breaks a limit too leaves what the first worker found") {
      plan.stopped(*follow, std::nullopt, "timed out after 1.5 s", true, 1.5);
      std::vector<result> const rs = std::move(plan).results();
      REQUIRE(rs.size() == 1);
      CHECK(rs[0].got == verdict::numeric);
      CHECK(rs[0].seconds == Approx(6.5));
      CHECK(rs[0].find_step<step::stopped>()->why == "timed out after 6 s");
    }
  }
  SECTION("an interrupted run follows nothing up") {
    plan.interrupt();
    plan.stopped(*a, decided(*ids[0], verdict::numeric), "its process died: killed by signal 2", false, 1);
    CHECK(plan.waiting() == 0);
    std::vector<result> const rs = std::move(plan).results();
    REQUIRE(rs.size() == 1);
    CHECK_FALSE(rs[0].limit);  // a signal is not a limit: a baseline counts the change
  }
  SECTION("a worker that stops before its trials end leaves an error that says why") {
    plan.stopped(*c, std::nullopt, "exceeded the memory limit of 2 GiB (--max-memory)", true, 3);
    std::vector<result> const rs = std::move(plan).results();
    REQUIRE(rs.size() == 1);
    CHECK(rs[0].got == verdict::error);
    REQUIRE(rs[0].failure);
    CHECK(rs[0].failure->what == failure::kind::stopped);
    CHECK(rs[0].limit);
  }
}

TEST_CASE("schedule: --exit-first ends the run at the first unexpected verdict", "[proofs][schedule]") {
  suite const s = three();
  std::vector<const identity*> const ids{&s.identities[0], &s.identities[1], &s.identities[2]};
  run_options options;
  options.exit_first = true;
  schedule plan(ids, options);
  auto const a = plan.next();
  REQUIRE(a);
  plan.finished(*a, decided(*ids[0], verdict::refuted), 1);  // p was to hold
  CHECK(plan.over());
  CHECK_FALSE(plan.next());
  CHECK(plan.waiting() == 0);
}

TEST_CASE("wire: requests and replies are read back whole; anything else is an error", "[proofs][wire]") {
  suite const s = three();
  for (const request& q : {request{0, stages::all}, request{41, stages::without_proof}})
    CHECK(parse_request(serialize(q)) == q);
  result r = decided(s.identities[1], verdict::conditional, 0.5);
  r.how = method::symbolic;
  r.trials.run = 300;
  r.trials.skip_reason = "qinv: [0 0 0 0] is not invertible";
  r.points = exact_points{8, 3200, false, 64};
  r.steps = {step::declined{step::declined::reason::not_factored, 1.5e7, 1e5}, step::checked{3, true},
             step::rejected_factor{{"U0", 1, "U(0)"}}, step::proof_failed{{failure::kind::unsound_factor, "U1", {"2"}}}};
  r.condition_factors = {{"U3", 1, "U(3)"}};
  reply const back = parse_reply(serialize(reply{true, r}));
  CHECK(back.final);
  CHECK(back.outcome.how == r.how);
  CHECK(back.outcome.trials == r.trials);
  CHECK(back.outcome.points == r.points);
  CHECK(back.outcome.steps == r.steps);
  CHECK(back.outcome.condition_factors == r.condition_factors);
  CHECK_THROWS_AS(parse_request("{\"identity\": 1, \"stages\": \"some\"}"), error);
  CHECK_THROWS_AS(parse_reply("P{}"), error);
  CHECK_THROWS_AS(parse_reply("{\"final\": true, \"result\": {\"how\": \"guessing\"}}"), error);
}
