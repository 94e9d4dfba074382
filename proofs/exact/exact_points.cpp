// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/exact/exact_points.hpp"

#include "proofs/exact/condition.hpp"
#include "proofs/exact/counterexample.hpp"
#include "proofs/prove/degree.hpp"
#include "proofs/exact/exact.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace mathc::proofs {

random_evaluation evaluate_randomly(const identity& id, std::uint64_t seed, int range, int attempts, bool fractions) {
  random_evaluation out;
  out.record.range = static_cast<std::size_t>(range);
  out.record.fractions = fractions;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> whole(-range, range), halvings(1, 3);
  auto draw = [&](std::mt19937_64& r) {
    double const n = whole(r);
    return fractions ? std::ldexp(n, -halvings(r)) : n;
  };
  for (int attempt = 0; attempt < attempts; ++attempt) {
    point p;
    for (const auto& b : id.scope) {
      if (b->from != binding::source::input) continue;
      input_value v{b->name, lang::is_complex(b->kind), {}, {}};
      for (std::size_t c = 0; c < lang::components(b->kind); ++c)
        v.components.emplace_back(draw(rng), v.complex ? draw(rng) : 0);
      p.push_back(std::move(v));
    }
    exact_result const e = exact_at(id, p);
    if (!e.defined) continue;
    ++out.record.points;
    if (!e.zero) {
      out.counter = counterexample_at(id, p, p, e);
      return out;
    }
  }
  return out;
}

namespace {

/// `e`, or, where it found no counterexample, one at points of halves, quarters and eighths: an identity that is not
/// rational (sin(pi*k)) may hold at every integer and nowhere else.
random_evaluation or_at_fractions(const identity& id, std::uint64_t seed, random_evaluation e) {
  if (e.counter) return e;
  random_evaluation f = evaluate_randomly(id, seed + 4, 16, 12, true);
  return f.counter ? f : e;
}

}  // namespace

std::optional<random_evaluation> draw_exact_points(const identity& id, const run_options& options,
                                                   const numeric_evidence& ev, const std::optional<proof>& pr) {
  if (options.replay || ev.counter || id.given_lhs) return std::nullopt;
  std::uint64_t const seed = identity_seed(options.seed, id);
  // Where the sides could not be evaluated symbolically, exact values may say why, where they are located.
  bool const not_evaluated = pr && pr->outcome == proof::status::error && !pr->counter;
  if (!pr || pr->outcome == proof::status::declined || not_evaluated) {
    // The set grows with the degree bound, so that the bound says something: a residual of degree 2001 may vanish
    // at every integer of [-1000, 1000].
    std::optional<std::size_t> const degree = numerator_degree_bound(id);
    int const range = degree ? static_cast<int>(std::clamp<std::size_t>(50 * *degree, 1000, 1 << 20)) : 1000;
    random_evaluation e = evaluate_randomly(id, seed + 2, range, 8);
    if (!e.counter) e.record.degree = degree;
    return degree ? e : or_at_fractions(id, seed, std::move(e));
  }
  if (pr->outcome == proof::status::zero || pr->counter) return std::nullopt;
  random_evaluation e = evaluate_randomly(id, seed + 1, 3, 40);
  if (!e.counter) e = evaluate_randomly(id, seed + 3, 1000, 12);
  return numerator_degree_bound(id) ? e : or_at_fractions(id, seed, std::move(e));
}

std::uint64_t check_seed(const identity& id) { return identity_seed(0x5ec0d, id); }

exact_check check_exactly(const identity& id, bool on_condition, bool fractions) {
  std::vector<exact_sample> const points = on_condition ? samples_on(id, condition_equations(id), check_seed(id), 2, 30)
                                                        : samples(id, check_seed(id), 3, 30);
  exact_check out;
  out.points = points.size();
  for (const auto& s : points)
    if (!s.value.zero) {
      out.counter = counterexample_at(id, s);
      return out;
    }
  if (on_condition || !fractions) return out;
  // A step may hold at integers only (k^(m + 1/2) taken for a root of k >= 0 is one at m = 1/2, k < 0): where
  // integers are special, fractions are tried as well.
  random_evaluation const halves = evaluate_randomly(id, check_seed(id) + 1, 6, 4, true);
  out.points += halves.record.points;
  out.counter = halves.counter;
  return out;
}

}  // namespace mathc::proofs
