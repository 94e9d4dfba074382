// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/evidence.hpp: the numeric stages of deciding an identity, before the proof. Trials at random inputs
// (proofs/trial.hpp); a failing trial shrunk (proofs/shrink.hpp) and checked in exact arithmetic, so that what
// refutes is never rounding; and exact evaluation at random integer points, the second opinion when no proof
// finishes.
#pragma once

#include "proofs/options.hpp"
#include "proofs/prove.hpp"
#include "proofs/suite.hpp"
#include "proofs/trial.hpp"
#include "proofs/verdict.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace mathc::proofs {

/// The evidence gathered in this process: the trials and, where one failed, a checked counterexample.
struct numeric_evidence {
  trial_outcome trials;
  std::optional<counterexample> counter;
  std::size_t false_alarms = 0;  ///< trial failures that the exact check showed to be rounding
};

/// The trials of `id` and, where one failed, its exact counterexample; with `options.replay`, the replayed
/// inputs only.
numeric_evidence gather(const identity& id, const run_options& options);

/// Exact evaluation at random integer points, Maple's testeq: the first point where LHS - RHS is not 0 is an exact
/// counterexample; if it vanishes at all of them, a non-zero numerator of degree d would have done so with
/// probability at most (d/|S|)^k (Schwartz-Zippel), S the integers drawn from and k the points where it is
/// defined.
struct random_evaluation {
  std::optional<counterexample> counter;
  std::size_t points = 0;  ///< where the identity was defined
  std::size_t set_size = 0;
  std::optional<std::size_t> degree;  ///< the identity's degree bound (proofs/degree.hpp), where it has one
};


/// `attempts` points with integer components in [-range, range], from `seed`; with `fractions`, each component
/// divided by 2, 4 or 8 (exact in a double): sin(pi*k) is 0 at every integer k.
random_evaluation evaluate_randomly(const identity& id, std::uint64_t seed, int range, int attempts,
                                    bool fractions = false);

/// The exact random points the verdict needs beside the trials and the proof: none when replaying, when a
/// counterexample is known, for an identity with a `given` condition, or when the proof settled it (0, or an
/// exact counterexample). Without a proof, or where the sides could not be evaluated symbolically, 8 points of
/// [-1000, 1000] and the degree bound: the second opinion. With a residual not shown to be 0, points that look
/// for a counterexample, small ones first.
std::optional<random_evaluation> exact_points(const identity& id, const run_options& options,
                                              const numeric_evidence& ev, const std::optional<proof>& pr);

/// "holds at 8 exact random points of [-1000, 1000], error probability <= (d/|S|)^k = p".
std::string schwartz_zippel_note(const random_evaluation& e);

}  // namespace mathc::proofs
