// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/gather/shrink.hpp: the simplest counterexample found, as Hypothesis finds it: the simplest points tried
// first, in order of size, then a known failing point shrunk toward small integers, zeros and fewer non-zero
// components. Every point kept refutes exactly (proofs/exact/exact.hpp), on the `given` condition where there is
// one; doubles only choose which points are worth the exact check. And the replay token that names a point.
#pragma once

#include "proofs/exact/exact.hpp"
#include "proofs/identity/suite.hpp"
#include "proofs/gather/trial.hpp"

#include <ginac/ginac.h>

#include <compare>
#include <optional>
#include <string>
#include <vector>

namespace mathc::proofs {

/// How simple a point is, compared in this order, smaller simpler: components that are not rational, then those
/// that are not integers, then the sum of the magnitudes, the components that are not 0, the negative ones.
struct point_size {
  std::size_t irrational = 0, fractional = 0;
  double magnitude = 0;
  std::size_t nonzero = 0, negative = 0;

  auto operator<=>(const point_size&) const = default;
};

/// The size of `p`'s components, exact where `p` says a value is not a double.
point_size size_of(const point& p);

/// A point where the identity is defined (on its condition) and LHS - RHS is exactly not 0.
struct refutation {
  point at;
  exact_result value;
};

/// The integer points with components in {-3..3}, smallest first (point_size), every input of `id` 0 but the
/// components of those it uses; at most `count`, all those of one magnitude before any of the next.
std::vector<point> simplest_points(const identity& id, std::size_t count);

/// The smallest refutation found: the simplest points first (with `given`, those on the condition, and points with
/// all components but one per equation of `condition` simple and those solved for exactly); then, if `known`
/// is given (it must refute, and be made of doubles) and nothing smaller was found, `known` shrunk: whole inputs
/// to 0, pairs of components to 0, each component to 0, to small integers, rounded, to a simple fraction, halved,
/// its sign flipped, each change kept only if the point still refutes exactly and is smaller. `known` itself
/// where nothing smaller refutes; nullopt when neither it nor a simple point does.
std::optional<refutation> smallest_refutation(const identity& id, const std::vector<GiNaC::ex>& condition,
                                              const std::optional<refutation>& known);

/// `U=0,0,0,1;A=1|2,0,0,0` (a complex component as `re|im`), doubles written so they read back exactly; only the
/// inputs the identity uses.
std::string replay_token(const identity& id, const point& p);

/// The point a replay token names, for `id`'s inputs (those it does not use at 0); a token that does not fit
/// them is a mathc::error.
point parse_replay(const identity& id, const std::string& token);

}  // namespace mathc::proofs
