// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/evidence.hpp"

#include "core/format.hpp"
#include "proofs/condition.hpp"
#include "proofs/degree.hpp"
#include "proofs/exact.hpp"
#include "proofs/shrink.hpp"
#include "proofs/sides.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace mathc::proofs {
namespace {

/// The inputs of `p` that the identity uses, for reports.
std::vector<input_value> shown_inputs(const identity& id, const point& p) {
  std::vector<std::string> const used = used_inputs(id);
  std::vector<input_value> out;
  for (const auto& v : p)
    if (std::find(used.begin(), used.end(), v.name) != used.end()) out.push_back(v);
  return out;
}

/// A trial failure as an exact counterexample, or nullopt when it was rounding. Without `given`, the shrunk point
/// (or the one found) is evaluated exactly; with one, the point is first moved exactly onto the condition, since a
/// trial's point is on it only up to rounding.
std::optional<counterexample> checked(const identity& id, const point& found, bool shrinkable,
                                      const std::vector<GiNaC::ex>& condition) {
  if (id.given_lhs) {
    std::optional<GiNaC::exmap> const on = project(id, condition, found);
    if (!on) return std::nullopt;
    exact_result const e = exact_at(id, *on);
    if (!e.defined || !e.on_condition || e.zero) return std::nullopt;
    counterexample c = counterexample_at(id, {*on, e});
    c.first_found = shown_inputs(id, found);
    return c;
  }
  point const small = shrinkable ? shrink(id, found) : found;
  for (const point* p : {&small, &found}) {
    exact_result const e = exact_at(id, *p);
    if (e.defined && !e.zero) {
      return counterexample{shown_inputs(id, *p), shown_inputs(id, found), e.difference, true, replay_token(id, *p),
                            e.sides};
    }
  }
  return std::nullopt;
}

/// The condition's equations, for moving trial failures onto it; none when it cannot be evaluated symbolically.
std::vector<GiNaC::ex> equations_of(const identity& id) {
  try {
    return condition_equations(id);
  } catch (const std::exception&) {
    return {};
  }
}

}  // namespace

numeric_evidence gather(const identity& id, const run_options& options) {
  numeric_evidence out;
  if (options.replay) {
    point const p = parse_replay(id, *options.replay);
    point_check const c = check_at(id, p);
    out.trials.trials = c.outcome == check::undefined ? 0 : 1;
    out.trials.skipped = c.outcome == check::undefined ? 1 : 0;
    out.trials.skip_reason = c.reason;
    if (c.outcome != check::undefined) {
      if (auto ce = checked(id, p, false, equations_of(id))) out.counter = ce;
      else out.trials.max_error = c.error;
    }
    return out;
  }
  out.trials = run_trials(id, options.trials, identity_seed(options.seed, id));
  std::vector<GiNaC::ex> const condition = out.trials.failures.empty() ? std::vector<GiNaC::ex>{} : equations_of(id);
  for (const point& p : out.trials.failures) {
    if ((out.counter = checked(id, p, true, condition))) break;
    ++out.false_alarms;
  }
  return out;
}

random_evaluation evaluate_randomly(const identity& id, std::uint64_t seed, int range, int attempts, bool fractions) {
  random_evaluation out;
  out.set_size = static_cast<std::size_t>(2 * range + 1);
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
    ++out.points;
    if (!e.zero) {
      out.counter =
          counterexample{shown_inputs(id, p), shown_inputs(id, p), e.difference, true, replay_token(id, p), e.sides};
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

std::optional<random_evaluation> exact_points(const identity& id, const run_options& options,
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
    if (!e.counter) e.degree = degree;
    return degree ? e : or_at_fractions(id, seed, std::move(e));
  }
  if (pr->outcome == proof::status::zero || pr->counter) return std::nullopt;
  random_evaluation e = evaluate_randomly(id, seed + 1, 3, 40);
  if (!e.counter) e = evaluate_randomly(id, seed + 3, 1000, 12);
  return numerator_degree_bound(id) ? e : or_at_fractions(id, seed, std::move(e));
}

std::string schwartz_zippel_note(const random_evaluation& e) {
  std::string note = "holds at " + std::to_string(e.points) + " exact random points of [-" +
                     std::to_string(e.set_size / 2) + ", " + std::to_string(e.set_size / 2) + "]";
  auto const d = e.degree;
  if (!d) return note + " (no degree bound: the identity is not rational, so no error probability)";
  // A bound of 0 (a constant residual) is true but reads as certainty: 1 is as valid, and never claims more.
  std::size_t const degree = std::max<std::size_t>(*d, 1);
  double const p = std::pow(static_cast<double>(degree) / static_cast<double>(e.set_size), static_cast<double>(e.points));
  return note + ", error probability <= (" + std::to_string(degree) + "/" + std::to_string(e.set_size) + ")^" +
         std::to_string(e.points) + " = " + num::format_number(std::min(p, 1.0));
}

}  // namespace mathc::proofs
