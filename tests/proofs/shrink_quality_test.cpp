// SPDX-License-Identifier: GPL-2.0-or-later
// tests/proofs/shrink_quality_test.cpp: how small the engine's counterexamples are, measured as an audit of them
// would: over mutants of every true identity of proofs/suites/ (tests/proofs/mutants.hpp) and a set of false
// identities of the kinds that once shrank badly (a `given`, near-miss constants, singular `let`s, both complex
// modes). For each refutation: are its inputs integers; is it minimal, no smaller point (proofs/gather/shrink.hpp's
// point_size) with components in {-3..3} refuting exactly, on the condition where there is one, by a search of its
// own; how long its evidence is; and is it the same size under three seeds.
#include "proofs/exact/condition.hpp"
#include "proofs/gather/shrink.hpp"
#include "proofs/identity/sides.hpp"
#include "proofs/run/runner.hpp"
#include "tests/proofs/mutants.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>

using namespace mathc;
using namespace mathc::proofs;

namespace {

/// False identities of the kinds the mutants have few of.
constexpr const char* extra_suite = R"(suite extra
vars U V : quat
vars A B : cquat
vars k : real
let bad = U/(0.1*3 - 0.3)
let n = unitV(U)
fails factor:        U^V == (V^U)*1.000001
fails offset:        sumsq(U) + 1e-12 == sumsq(U)
fails tiny_offset:   U(1)*V(2) + 1e-20 == V(2)*U(1)
fails unused_let:    U*V == V*U
fails unit_let:      n(0) == 1
fails given_sphere:  U(3) == 0 given sumsq(U) == 1
fails given_line:    U^V == V^U given U(1) == V(2)
fails given_plane:   U*x0 == U given U(0) + U(1) + U(2) == 1
fails given_weak:    qinv(U)^U == U^qinv(U)*2 given U(2)*U(3) == 0
fails given_root:    k == 1 given k^2 == 2
mode default
fails cq_commutes:   A^B == B^A
fails cq_inverse:    qinv(A)^A == x0*1.000001
fails cq_given:      A^B == B^A given real(A) == imag(B)
mode dual
fails dual_commutes: A^B == B^A
fails dual_inverse:  A^qinv(A) == x0 + 1e-12*x0
)";

point as_point_of(const identity& id, const counterexample& c) {
  point p;
  for (const auto& b : id.scope) {
    if (b->from != binding::source::input) continue;
    input_value v{b->name, lang::is_complex(b->kind), std::vector<std::complex<double>>(lang::components(b->kind)), {}};
    for (const auto& shown : c.inputs)
      if (shown.name == b->name) v = shown;
    p.push_back(v);
  }
  return p;
}

bool integer_inputs(const counterexample& c) {
  for (const auto& v : c.inputs) {
    if (!v.exact.empty()) return false;
    for (auto z : v.components)
      if (std::trunc(z.real()) != z.real() || std::trunc(z.imag()) != z.imag()) return false;
  }
  return true;
}

/// A point smaller than `c` with components in {-3..3} that refutes exactly, by a search of its own: every
/// such point of the used inputs' components, depth first; doubles choose the ones to check exactly where they
/// show the sides apart at all (without `given`), or where the condition's equations vanish (with one).
std::optional<std::string> smaller_refutation(const identity& id, const counterexample& c) {
  point const at = as_point_of(id, c);
  point_size const limit = size_of(at);
  std::vector<std::string> const used = used_inputs(id);
  std::vector<std::pair<std::size_t, std::pair<std::size_t, bool>>> slots;
  for (std::size_t k = 0; k < at.size(); ++k) {
    if (std::find(used.begin(), used.end(), at[k].name) == used.end()) continue;
    for (std::size_t j = 0; j < at[k].components.size(); ++j) {
      slots.push_back({k, {j, false}});
      if (at[k].complex) slots.push_back({k, {j, true}});
    }
  }
  point p = at;
  for (auto& v : p) {
    v.exact.clear();
    for (auto& z : v.components) z = 0;
  }
  // Smallest magnitudes first, each walked depth first, until the limit or enough points.
  std::vector<point> candidates;
  std::function<void(std::size_t, int)> walk = [&](std::size_t s, int left) {
    if (s == slots.size()) {
      if (left == 0 && size_of(p) < limit) candidates.push_back(p);
      return;
    }
    auto& z = p[slots[s].first].components[slots[s].second.first];
    for (int x : {0, 1, -1, 2, -2, 3, -3}) {
      if (std::abs(x) > left) continue;
      z = slots[s].second.second ? std::complex<double>(z.real(), x) : std::complex<double>(x, z.imag());
      walk(s + 1, left - std::abs(x));
    }
    z = slots[s].second.second ? std::complex<double>(z.real(), 0) : std::complex<double>(0, z.imag());
  };
  for (int m = 0; m <= std::min(limit.magnitude, 3.0 * slots.size()) && candidates.size() < 100000; ++m) walk(0, m);
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const point& a, const point& b) { return size_of(a) < size_of(b); });
  std::vector<GiNaC::ex> const condition = condition_equations(id);
  std::vector<GiNaC::ex> const symbols = input_symbols(id);
  std::vector<point_check> const checks = id.given_lhs ? std::vector<point_check>{} : check_points(id, candidates);
  std::size_t exact = 0;
  for (std::size_t k = 0; k < candidates.size() && exact < 2000; ++k) {
    if (id.given_lhs) {
      GiNaC::exmap values;
      std::size_t s = 0;
      for (const auto& v : candidates[k])
        for (auto z : v.components) {
          values[symbols[s++]] = GiNaC::numeric(static_cast<long>(z.real()));
          if (v.complex) values[symbols[s++]] = GiNaC::numeric(static_cast<long>(z.imag()));
        }
      bool const on = std::all_of(condition.begin(), condition.end(), [&](const GiNaC::ex& g) {
        return g.subs(values).is_zero();
      });
      if (!on) continue;
    } else if (checks[k].outcome == check::undefined || checks[k].difference == 0) {
      continue;
    }
    ++exact;
    exact_result const e = exact_at(id, candidates[k]);
    if (e.defined && e.on_condition && !e.zero) return replay_token(id, candidates[k]);
  }
  return std::nullopt;
}

std::size_t evidence_length(const counterexample& c) {
  std::size_t n = c.replay.size();
  for (const auto* texts : {&c.difference, &c.sides.lhs, &c.sides.rhs})
    for (const auto& t : *texts) n += t.size() + 1;
  return n;
}

}  // namespace

TEST_CASE("counterexamples are small integers, minimal, short and the same under other seeds", "[proofs][shrink]") {
  std::deque<suite> suites;  // the identities point into them
  std::vector<const identity*> ids;
  for (const auto& entry : std::filesystem::directory_iterator(MATHC_SUITES_DIR)) {
    if (entry.path().extension() != ".mcv") continue;
    auto const file = test::read_suite_file(entry.path());
    suite const original = parse_suite(file);
    std::vector<test::mutant> const made = test::mutants_of(original, 3);
    auto const mutated = std::make_shared<lang::source_file>(lang::source_file{file->name, test::suite_with(original, made)});
    suites.push_back(parse_suite(mutated));
    for (const auto& id : suites.back().identities)
      if (id.name.find("__m") != std::string::npos) ids.push_back(&id);
  }
  suites.push_back(parse_suite(std::make_shared<lang::source_file>(lang::source_file{"extra.mcv", extra_suite})));
  for (const auto& id : suites.back().identities) ids.push_back(&id);

  run_options options;
  options.trials = 200;
  options.timeout = 10;
  options.jobs = 2;
  std::vector<std::vector<result>> by_seed;
  for (std::uint64_t seed : {run_options{}.seed, std::uint64_t{1}, std::uint64_t{2}}) {
    options.seed = seed;
    by_seed.push_back(run(ids, options));
  }
  const std::vector<result>& results = by_seed[0];

  // The figures of the mutants, and of the extra set, apart.
  struct tally {
    std::size_t refuted = 0, integer = 0, minimal = 0, stable = 0, longest = 0;
    double percent(std::size_t part) const { return refuted ? 100.0 * part / refuted : 100.0; }
  } mutants, extra;
  bool const verbose = std::getenv("MATHC_SHRINK_VERBOSE") != nullptr;
  for (std::size_t k = 0; k < results.size(); ++k) {
    const result& r = results[k];
    if (!r.counter || !r.counter->exact) continue;
    tally& t = ids[k]->suite == "extra" ? extra : mutants;
    ++t.refuted;
    bool const whole = integer_inputs(*r.counter);
    t.integer += whole;
    std::optional<std::string> const smaller = smaller_refutation(*ids[k], *r.counter);
    t.minimal += !smaller;
    std::size_t const length = evidence_length(*r.counter);
    t.longest = std::max(t.longest, length);
    point_size const size = size_of(as_point_of(*ids[k], *r.counter));
    bool same = true;
    for (std::size_t s = 1; s < by_seed.size(); ++s) {
      const result& other = by_seed[s][k];
      same = same && other.counter && size_of(as_point_of(*ids[k], *other.counter)) == size;
    }
    t.stable += same;
    std::string const what = qualified_name(*ids[k]) + ": " + ids[k]->statement() + " at " + r.counter->replay;
    INFO(what);
    if (verbose) {
      if (smaller) std::cout << what << ": not minimal, " << *smaller << " also refutes\n";
      if (!whole) std::cout << what << ": not integers\n";
      if (!same) std::cout << what << ": another seed gives a counterexample of another size\n";
    }
    // A small counterexample's evidence is short, where one exists: long only where the identity's values are.
    if ((whole && size.magnitude <= 12) || smaller) CHECK(length <= 400);
  }
  for (const auto& [name, t] : {std::pair{"mutants of proofs/suites/", mutants}, std::pair{"the extra set", extra}})
    std::cout << name << ": " << t.refuted << " counterexamples, integer inputs " << t.percent(t.integer)
              << "%, minimal " << t.percent(t.minimal) << "%, the same size under 3 seeds " << t.percent(t.stable)
              << "%, longest evidence " << t.longest << " characters\n";
  REQUIRE(mutants.refuted >= 250);
  CHECK(mutants.percent(mutants.integer) >= 98);
  CHECK(mutants.percent(mutants.minimal) >= 95);
  CHECK(mutants.percent(mutants.stable) >= 90);
  // The extra set: each kind's counterexample is integer but k = sqrt(2) on k^2 == 2, and minimal.
  REQUIRE(extra.refuted >= 15);
  CHECK(extra.integer + 1 >= extra.refuted);
  CHECK(extra.minimal == extra.refuted);
}
