// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/judge.hpp: the last stage of deciding an identity: its verdict from the numeric evidence and the proof.
// Only an exact counterexample refutes; only a proof (checked again exactly) proves; a proof and a
// counterexample that disagree are an error, never a verdict. What each verdict means: docs/verdicts.md.
#pragma once

#include "proofs/evidence.hpp"
#include "proofs/options.hpp"
#include "proofs/prove.hpp"
#include "proofs/suite.hpp"
#include "proofs/verdict.hpp"

#include <optional>
#include <string>

namespace mathc::proofs {

/// The verdict of `id`. `pr` is empty when the proof did not finish (then exact random points are the second
/// opinion) or, replaying, was not run.
result judge(const identity& id, const run_options& options, numeric_evidence ev, const std::optional<proof>& pr,
             double seconds);

/// An `error` verdict for `id`, saying `why`.
result failed(const identity& id, const std::string& why, double seconds);

}  // namespace mathc::proofs
