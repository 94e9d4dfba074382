// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/exact/counterexample.hpp: exact counterexamples, built in one place from an exact value at a point (a trial's
// shrunk point, a random exact point, a point solved onto a condition), so that each shows the same things: the
// inputs the identity uses, the point first found, the exact difference and sides, and a replay token.
#pragma once

#include "proofs/exact/condition.hpp"
#include "proofs/exact/exact.hpp"
#include "proofs/identity/suite.hpp"
#include "proofs/gather/trial.hpp"

namespace mathc::proofs {

/// The counterexample at `at`, where `e` (exact_at(id, at): defined, not 0) was found; `found` is where the search
/// first failed, before shrinking.
counterexample counterexample_at(const identity& id, const point& at, const point& found, const exact_result& e);

/// The same at an exact sample, which may have values that are not doubles (a point on a condition).
counterexample counterexample_at(const identity& id, const exact_sample& s);

}  // namespace mathc::proofs
