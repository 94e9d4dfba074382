// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/gather/gather.hpp: the numeric stage of deciding an identity, before the proof. Trials at random inputs
// (proofs/gather/trial.hpp), and a failing trial shrunk (proofs/gather/shrink.hpp) and checked in exact arithmetic, so that what
// refutes is never rounding.
#pragma once

#include "proofs/identity/options.hpp"
#include "proofs/identity/suite.hpp"
#include "proofs/gather/trial.hpp"
#include "proofs/judge/verdict.hpp"

#include <optional>

namespace mathc::proofs {

/// The evidence gathered in this process: the trials and, where one failed, a checked counterexample.
struct numeric_evidence {
  trial_record trials;
  std::optional<counterexample> counter;
};

/// The trials of `id` and, where one failed, its exact counterexample; with `options.replay`, the replayed
/// inputs only.
numeric_evidence gather(const identity& id, const run_options& options);

/// `c` (an exact counterexample the proof or exact random points found) made as small as gather() makes the
/// trials' (proofs/gather/shrink.hpp); `c` itself where nothing smaller refutes.
counterexample smallest_counterexample(const identity& id, const counterexample& c);

}  // namespace mathc::proofs
