// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/judge/judge.hpp"

#include "core/lang/source.hpp"

#include <utility>

namespace mathc::proofs {
namespace {

/// A result for `id` with nothing decided yet.
result started(const identity& id, double seconds) {
  result r;
  r.suite = id.suite;
  r.name = id.name;
  r.statement = id.statement();
  if (id.file) {
    r.file = id.file->name;
    r.line = id.line;
  }
  r.expected = id.expected;
  r.seconds = seconds;
  return r;
}

/// Exact random points as the evidence where no proof settled the identity: their counterexample, or, where they
/// all vanished, their record.
void take_points(result& r, std::optional<counterexample>& counter, const std::optional<random_evaluation>& points) {
  if (counter || !points) return;
  if (points->counter) counter = points->counter;
  else if (points->record.points) r.points = points->record;
  else return;
  r.how = method::exact_points;
}

/// An error verdict for `why`; a failure of the proof found before it is kept as a step.
void fail(result& r, failure why) {
  if (r.failure) r.steps.insert(r.steps.begin(), step::proof_failed{*r.failure});
  r.got = verdict::error;
  r.failure = std::move(why);
}

}  // namespace

result judge(const identity& id, const run_options& options, numeric_evidence ev, const std::optional<proof>& pr,
             const std::optional<random_evaluation>& points, double seconds) {
  result r = started(id, seconds);
  r.trials = ev.trials;
  r.how = method::trials;
  bool const refuted_numerically = ev.counter.has_value();
  if (options.replay) {
    // No search and no proof: the replayed inputs alone.
    r.how = method::replay;
    r.got = refuted_numerically ? verdict::refuted : r.trials.run ? verdict::numeric : verdict::error;
  } else if (!pr || pr->outcome == proof::status::declined) {
    // The proof did not finish (the caller says why) or was not tried: exact values at random points are the
    // second opinion.
    if (pr) r.steps = pr->steps;
    take_points(r, ev.counter, points);
    r.got = ev.counter ? verdict::refuted : r.trials.run ? verdict::numeric : verdict::error;
  } else if (pr->outcome == proof::status::error) {
    // A second check that disagreed is an error whatever else was found; otherwise an exact counterexample stands,
    // and where the sides could not be taken symbolically (a complex root of an input), exact random points are
    // evidence as they are for a proof that did not finish.
    r.failure = pr->failure;
    if (pr->counter) {
      ev.counter = pr->counter;
      r.how = pr->how;
      r.got = verdict::error;
    } else {
      take_points(r, ev.counter, points);
      r.got = ev.counter ? verdict::refuted : r.points && r.trials.run ? verdict::numeric : verdict::error;
      if (r.got != verdict::error) r.steps.push_back(step::proof_failed{*std::exchange(r.failure, std::nullopt)});
    }
  } else if (pr->outcome == proof::status::zero) {
    r.how = pr->how;
    r.got = verdict::proved;
    if (refuted_numerically) fail(r, failure{failure::kind::proof_contradicted, {}, {}});
    r.steps.insert(r.steps.end(), pr->steps.begin(), pr->steps.end());
  } else {
    // Not 0, or not shown to be: only an exact counterexample refutes, and a condition needs one off it.
    r.how = pr->how;
    r.residual = pr->residual;
    r.condition = pr->condition();
    r.condition_factors = pr->condition_factors;
    if (!ev.counter) ev.counter = pr->counter;
    if (!ev.counter && points) ev.counter = points->counter;
    if (!ev.counter && pr->outcome == proof::status::nonzero) r.steps.push_back(step::residual_without_counterexample{});
    r.steps.insert(r.steps.end(), pr->steps.begin(), pr->steps.end());
    if (!ev.counter) r.got = verdict::numeric;
    else r.got = r.condition && !id.given_lhs ? verdict::conditional : verdict::refuted;
  }
  if (r.trials.run == 0 && r.trials.skipped > 0 && r.got == verdict::proved) r.steps.push_back(step::undefined_in_doubles{});
  if (r.trials.run == 0 && r.trials.skipped > 0 && r.got != verdict::proved && !ev.counter)
    fail(r, failure{failure::kind::undefined_everywhere, {}, {}});
  r.counter = ev.counter;
  return r;
}

result failed(const identity& id, failure why, double seconds) {
  result r = started(id, seconds);
  r.failure = std::move(why);
  return r;
}

}  // namespace mathc::proofs
