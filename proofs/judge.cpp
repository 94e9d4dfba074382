// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/judge.hpp"

namespace mathc::proofs {
namespace {

std::string plural(std::size_t n, const char* word) { return std::to_string(n) + " " + word + (n == 1 ? "" : "s"); }

}  // namespace

result judge(const identity& id, const run_options& options, numeric_evidence ev, const std::optional<proof>& pr,
             const std::optional<random_evaluation>& points, double seconds) {
  result r;
  r.suite = id.suite;
  r.name = id.name;
  r.statement = id.statement();
  r.expected = id.expected;
  r.trials = ev.trials.trials;
  r.skipped = ev.trials.skipped;
  r.max_error = ev.trials.max_error;
  r.seconds = seconds;
  std::vector<std::string> notes;
  if (r.skipped) notes.push_back("skipped " + plural(r.skipped, "input") + " where it is undefined: " + ev.trials.skip_reason);
  if (!ev.trials.note.empty()) notes.push_back(ev.trials.note);

  bool const refuted_numerically = ev.counter.has_value();
  if (options.replay) {
    // No search and no proof: the replayed inputs alone.
    r.got = refuted_numerically ? verdict::refuted : r.trials ? verdict::numeric : verdict::error;
    if (!refuted_numerically && r.trials) notes.insert(notes.begin(), "holds at the replayed inputs");
  } else if (!pr || pr->outcome == proof::status::declined) {
    // The proof did not finish (the caller says why) or was not tried: exact values at random points are the
    // second opinion.
    if (pr) notes.insert(notes.begin(), pr->message);
    if (!refuted_numerically && points) {
      if (points->counter) ev.counter = points->counter;
      else if (points->points) notes.insert(notes.begin(), schwartz_zippel_note(*points));
    }
    r.got = ev.counter ? verdict::refuted : r.trials ? verdict::numeric : verdict::error;
  } else if (pr->outcome == proof::status::error) {
    notes.insert(notes.begin(), pr->message);
    // A second check that disagreed is an error whatever else was found; otherwise an exact counterexample stands,
    // and where the sides could not be taken symbolically (a complex root of an input), exact random points are
    // evidence as they are for a proof that did not finish.
    if (pr->counter) {
      ev.counter = pr->counter;
      r.got = verdict::error;
    } else {
      if (!refuted_numerically && points && points->counter) ev.counter = points->counter;
      else if (!refuted_numerically && points && points->points) notes.insert(notes.begin(), schwartz_zippel_note(*points));
      r.got = ev.counter ? verdict::refuted : points && points->points && r.trials ? verdict::numeric : verdict::error;
    }
  } else if (pr->outcome == proof::status::zero) {
    if (refuted_numerically) {
      r.got = verdict::error;
      notes.insert(notes.begin(), "the symbolic proof and the exact counterexample disagree: a bug in a backend");
    } else {
      r.got = verdict::proved;
    }
    notes.insert(notes.end(), pr->notes.begin(), pr->notes.end());
  } else {
    // Not 0, or not shown to be: only an exact counterexample refutes, and a condition needs one off it.
    r.residual = pr->residual;
    r.condition = pr->condition();
    r.condition_factors = pr->condition_factors;
    if (!ev.counter) ev.counter = pr->counter;
    if (!ev.counter && points) ev.counter = points->counter;
    notes.insert(notes.end(), pr->notes.begin(), pr->notes.end());
    if (!ev.counter) {
      r.got = verdict::numeric;
      if (pr->outcome == proof::status::nonzero)
        notes.insert(notes.begin(), "the residual is not 0, but no exact counterexample was found");
    } else {
      r.got = r.condition && !id.given_lhs ? verdict::conditional : verdict::refuted;
    }
  }
  if (r.trials == 0 && r.skipped > 0 && r.got == verdict::proved)
    notes.insert(notes.begin() + 1, "every trial, in doubles, is undefined where the exact values are defined: "
                                    "Math-c's doubles and the exact values disagree, and the verdict is about the "
                                    "exact values");
  if (r.trials == 0 && r.skipped > 0 && r.got != verdict::proved && !ev.counter) {
    r.got = verdict::error;
    notes.insert(notes.begin(), "undefined at every input tried");
  }
  r.counter = ev.counter;
  if (!notes.empty()) {
    std::string m;
    for (const auto& n : notes) m += (m.empty() ? "" : "; ") + n;
    r.message = m;
  }
  return r;
}

result failed(const identity& id, const std::string& why, double seconds) {
  result r;
  r.suite = id.suite;
  r.name = id.name;
  r.statement = id.statement();
  r.expected = id.expected;
  r.got = verdict::error;
  r.message = why;
  r.seconds = seconds;
  return r;
}

}  // namespace mathc::proofs
