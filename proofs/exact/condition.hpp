// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/exact/condition.hpp: exact points of an identity where a set of polynomial equations holds: on its `given`
// condition, or on a factor of its residual that is offered as a condition. The identity is evaluated exactly
// there (proofs/exact/exact.hpp), so what these points show is never rounding.
#pragma once

#include "proofs/exact/exact.hpp"
#include "proofs/identity/suite.hpp"
#include "proofs/judge/verdict.hpp"

#include <ginac/ginac.h>

#include <cstdint>
#include <optional>
#include <vector>

namespace mathc::proofs {

/// The `given` condition as equations: the numerator of each non-zero component (real and imaginary part) of
/// P - Q over the inputs' symbols. Empty without `given`.
std::vector<GiNaC::ex> condition_equations(const identity& id);

/// A point of `id` where `equations` hold exactly, and the identity's exact value there.
struct exact_sample {
  GiNaC::exmap values;
  exact_result value;
};

/// Up to `count` points on each component of `equations` (proofs/prove/variety.hpp) where the identity is defined,
/// from `attempts` draws per component, small integers first, points with rational values preferred.
std::vector<exact_sample> samples_on(const identity& id, const std::vector<GiNaC::ex>& equations, std::uint64_t seed,
                                     std::size_t count, int attempts);

/// Exact points where the identity is defined, all inputs random integers, as above, on its `given` condition or
/// not: for a proof that did not use the condition.
std::vector<exact_sample> samples(const identity& id, std::uint64_t seed, std::size_t count, int attempts);

/// The trial point `p`, moved exactly onto `equations`: each component kept as the rational its double is, but
/// one per equation, solved for. Nullopt when no real solution is there.
std::optional<GiNaC::exmap> project(const identity& id, const std::vector<GiNaC::ex>& equations, const point& p);

}  // namespace mathc::proofs
