// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/judge/judge.hpp: the last stage of deciding an identity: its verdict from the numeric evidence, the proof and
// the exact random points, a pure function of them (it evaluates nothing).
// Only an exact counterexample refutes; only a proof (checked again exactly) proves; a proof and a
// counterexample that disagree are an error, never a verdict. What each verdict means: docs/verdicts.md.
#pragma once

#include "proofs/exact/exact_points.hpp"
#include "proofs/gather/gather.hpp"
#include "proofs/identity/options.hpp"
#include "proofs/prove/prove.hpp"
#include "proofs/identity/suite.hpp"
#include "proofs/judge/verdict.hpp"

#include <optional>

namespace mathc::proofs {

/// The verdict of `id`, computed from what the stages before found and nothing else. `pr` is empty when the proof
/// did not finish or, replaying, was not run; `points` are draw_exact_points() of the same evidence and proof.
result judge(const identity& id, const run_options& options, numeric_evidence ev, const std::optional<proof>& pr,
             const std::optional<random_evaluation>& points, double seconds);

/// An `error` verdict for `id`, for `why`.
result failed(const identity& id, failure why, double seconds);

}  // namespace mathc::proofs
