// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/gather/shrink.hpp: a failing input shrunk, while it still fails, toward small integers, zeros and fewer
// non-zero components, as RapidCheck and Hypothesis shrink; and the replay token that names a point.
#pragma once

#include "proofs/identity/suite.hpp"
#include "proofs/gather/trial.hpp"

#include <string>

namespace mathc::proofs {

/// The smallest failing point found from `p` (which must fail) within `budget` evaluations. Each step keeps a
/// change only if the identity still fails there: whole inputs set to 0, then each component tried at 0, at
/// ±1, rounded, truncated and halved.
point shrink(const identity& id, point p, std::size_t budget = 4000);

/// `U=0,0,0,1;A=1|2,0,0,0` (a complex component as `re|im`), doubles written so they read back exactly; only the
/// inputs the identity uses.
std::string replay_token(const identity& id, const point& p);

/// The point a replay token names, for `id`'s inputs (those it does not use at 0); a token that does not fit
/// them is a mathc::error.
point parse_replay(const identity& id, const std::string& token);

}  // namespace mathc::proofs
