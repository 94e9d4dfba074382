// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/gather/gather.hpp"

#include "proofs/exact/condition.hpp"
#include "proofs/exact/counterexample.hpp"
#include "proofs/exact/exact.hpp"
#include "proofs/gather/shrink.hpp"
#include "proofs/identity/sides.hpp"

#include <algorithm>


namespace mathc::proofs {
namespace {

/// A trial failure as an exact refutation: with `given`, moved exactly onto the condition first, since a trial's
/// point is on it only up to rounding. Nullopt when it was rounding, or could not be moved onto the condition;
/// `uncomputed` is set where its exact value could not be computed (a power past the limit of bits).
std::optional<refutation> checked(const identity& id, const point& found, const std::vector<GiNaC::ex>& condition,
                                  bool& uncomputed) {
  try {
    if (id.given_lhs && !condition.empty()) {
      std::optional<GiNaC::exmap> const on = project(id, condition, found);
      if (!on) return std::nullopt;
      exact_result e = exact_at(id, *on);
      if (e.refutes()) return refutation{as_point(id, *on), std::move(e)};
      return std::nullopt;
    }
    exact_result e = exact_at(id, found);
    if (e.refutes()) return refutation{found, std::move(e)};
  } catch (const error&) {
    uncomputed = true;
  }
  return std::nullopt;
}

/// The simplest points where the doubles fail (on the condition, with `given`), as Hypothesis tries simple
/// examples first: a claim false only at zeros and units is caught whatever the trials drew.
std::vector<point> simplest_failures(const identity& id) {
  std::vector<point> const simplest = simplest_points(id, 256);
  std::vector<bool> const on = on_condition_in_doubles(id, simplest);
  std::vector<point> candidates;
  for (std::size_t k = 0; k < simplest.size(); ++k)
    if (on[k]) candidates.push_back(simplest[k]);
  std::vector<point_check> const checks = check_points(id, candidates);
  std::vector<point> out;
  for (std::size_t k = 0; k < candidates.size() && out.size() < 8; ++k)
    if (checks[k].outcome == check::fails) out.push_back(candidates[k]);
  return out;
}

/// The replayed inputs alone, exactly: the point as given, never moved onto a `given` condition. One off it is an
/// error that says so.
numeric_evidence replayed(const identity& id, const std::string& token) {
  numeric_evidence out;
  point const p = parse_replay(id, token);
  exact_result const e = exact_at(id, p);
  out.trials.replayed = replay_token(id, p);
  if (!e.defined) {
    out.trials.skipped = 1;
    out.trials.skip_reason = e.reason;
    return out;
  }
  if (!e.on_condition)
    throw error("--replay: the inputs " + replay_token(id, p) + " are not on the condition `" +
                id.file->text.substr(id.given_lhs->span.offset, id.given_rhs->span.end() - id.given_lhs->span.offset) +
                "`, so they neither refute nor confirm it");
  out.trials.run = 1;
  if (!e.zero) out.counter = counterexample_at(id, p, p, e);
  else out.trials.max_error = check_at(id, p).error;
  return out;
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

counterexample smallest_counterexample(const identity& id, const counterexample& c) {
  // A point of doubles is shrunk from; one with exact values that are not doubles (a root on a condition) is only
  // compared with what the simplest points give.
  std::optional<refutation> known;
  bool const doubles = std::all_of(c.inputs.begin(), c.inputs.end(), [](const input_value& v) { return v.exact.empty(); });
  if (doubles) {
    point const p = parse_replay(id, c.replay);
    exact_result e = exact_at(id, p);
    if (e.refutes()) known = refutation{p, std::move(e)};
  }
  std::optional<refutation> const best = smallest_refutation(id, equations_of(id), known);
  if (!best || (!doubles && !(size_of(best->at) < size_of(c.inputs)))) return c;
  counterexample out = counterexample_at(id, best->at, best->at, best->value);
  out.first_found = c.first_found;
  return out;
}

numeric_evidence gather(const identity& id, const run_options& options) {
  if (options.replay) return replayed(id, *options.replay);
  numeric_evidence out;
  trial_outcome const trials = run_trials(id, options.trials, identity_seed(options.seed, id));
  out.trials = trials.record;
  std::vector<point> const failures = trials.failures.empty() && options.trials > 0 ? simplest_failures(id) : trials.failures;
  if (failures.empty()) return out;
  // The first failure that refutes exactly is made small (proofs/gather/shrink.hpp); where none does but one
  // could not be computed exactly, the simplest points may still refute. `condition` empty with a `given`: none
  // could be taken, or every equation is 0 (then it holds everywhere, and exact_at checks each point is on it).
  std::vector<GiNaC::ex> const condition = equations_of(id);
  std::optional<refutation> start;
  bool unknown = false;
  const point* found = nullptr;
  for (const point& p : failures) {
    found = &p;
    bool uncomputed = false;
    if ((start = checked(id, p, condition, uncomputed))) break;
    if (uncomputed) unknown = true;
    else ++out.trials.false_alarms;
  }
  if (!start && !unknown) return out;
  if (std::optional<refutation> const best = smallest_refutation(id, condition, start))
    out.counter = counterexample_at(id, best->at, *found, best->value);
  return out;
}

}  // namespace mathc::proofs
