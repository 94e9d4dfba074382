// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/gather/gather.hpp"

#include "proofs/exact/condition.hpp"
#include "proofs/exact/counterexample.hpp"
#include "proofs/exact/exact.hpp"
#include "proofs/gather/shrink.hpp"
#include "proofs/identity/sides.hpp"

namespace mathc::proofs {
namespace {

/// A trial failure as an exact counterexample, or nullopt when it was rounding. Without `given`, the shrunk point
/// (or the one found) is evaluated exactly; with one, the point is first moved exactly onto the condition, since a
/// trial's point is on it only up to rounding. `condition` empty with a `given`: none could be taken, or every
/// equation is 0.
std::optional<counterexample> checked(const identity& id, const point& found, bool shrinkable,
                                      const std::vector<GiNaC::ex>& condition) {
  // A condition with no equation left (each coefficient certified 0) holds everywhere: the point is shrunk as
  // without one, and exact_at still checks that the shrunk point is on it.
  if (id.given_lhs && !condition.empty()) {
    std::optional<GiNaC::exmap> const on = project(id, condition, found);
    if (!on) return std::nullopt;
    exact_result const e = exact_at(id, *on);
    if (!e.defined || !e.on_condition || e.zero) return std::nullopt;
    return counterexample_at(id, as_point(id, *on), found, e);
  }
  point const small = shrinkable ? shrink(id, found) : found;
  for (const point* p : {&small, &found}) {
    exact_result const e = exact_at(id, *p);
    if (e.defined && e.on_condition && !e.zero) return counterexample_at(id, *p, found, e);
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
    out.trials.run = c.outcome == check::undefined ? 0 : 1;
    out.trials.skipped = c.outcome == check::undefined ? 1 : 0;
    out.trials.skip_reason = c.reason;
    if (c.outcome != check::undefined) {
      if (auto ce = checked(id, p, false, equations_of(id))) out.counter = ce;
      else out.trials.max_error = c.error;
    }
    return out;
  }
  trial_outcome const trials = run_trials(id, options.trials, identity_seed(options.seed, id));
  out.trials = trials.record;
  std::vector<GiNaC::ex> const condition = trials.failures.empty() ? std::vector<GiNaC::ex>{} : equations_of(id);
  for (const point& p : trials.failures) {
    if ((out.counter = checked(id, p, true, condition))) break;
    ++out.trials.false_alarms;
  }
  return out;
}

}  // namespace mathc::proofs
