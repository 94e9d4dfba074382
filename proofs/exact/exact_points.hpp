// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/exact/exact_points.hpp: exact evaluation at random points, in one place: the verdict's second opinion where no
// proof finished (Maple's testeq, with the Schwartz-Zippel bound), the search for a counterexample where a residual
// was not shown to be 0, and the exact second check of every proof.
#pragma once

#include "proofs/gather/gather.hpp"
#include "proofs/identity/options.hpp"
#include "proofs/prove/prove.hpp"
#include "proofs/identity/suite.hpp"
#include "proofs/judge/verdict.hpp"

#include <cstdint>
#include <optional>

namespace mathc::proofs {

/// Exact evaluation at random points: the first point where LHS - RHS is not 0 is a counterexample; where it
/// vanishes at all of them, `record` says how many, from which set, and the degree bound.
struct random_evaluation {
  std::optional<counterexample> counter;
  exact_points record;
};

/// `attempts` points with integer components in [-range, range], from `seed`; with `fractions`, each component
/// divided by 2, 4 or 8 (exact in a double): sin(pi*k) is 0 at every integer k.
random_evaluation evaluate_randomly(const identity& id, std::uint64_t seed, int range, int attempts,
                                    bool fractions = false);

/// The exact random points the verdict needs beside the trials and the proof: none when replaying, when a
/// counterexample is known, for an identity with a `given` condition, or when the proof settled it (0, or an
/// exact counterexample). Without a proof, or where the sides could not be evaluated symbolically, 8 points of
/// [-1000, 1000] or wider and the degree bound: the second opinion. With a residual not shown to be 0, points
/// that look for a counterexample, small ones first.
std::optional<random_evaluation> draw_exact_points(const identity& id, const run_options& options,
                                                   const numeric_evidence& ev, const std::optional<proof>& pr);

/// The second check of a proof: LHS - RHS evaluated exactly at 3 random integer points where the identity is
/// defined, or with `on_condition` at 2 exact points of each component of its `given` condition; with `fractions`
/// (an identity with a power whose exponent has inputs in it), at 4 more draws of halves, quarters and eighths.
struct exact_check {
  std::size_t points = 0;                 ///< where it was evaluated
  std::optional<counterexample> counter;  ///< the first point where it is not 0
};
exact_check check_exactly(const identity& id, bool on_condition, bool fractions = false);

/// The exact points of a proof's check and of its conditions are fixed by the identity's name: reports repeat.
std::uint64_t check_seed(const identity& id);

}  // namespace mathc::proofs
