// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/gather/trial.hpp: random numeric trials of an identity, a batch of inputs per walk of its tree. Inputs mix
// scales and structure as property-testing tools draw them: normals, small integers, zeros in single components,
// single non-zero components, very large and very small magnitudes, and null elements (a complex quaternion
// with det(A) = 0, or Ar = 0). A `given` condition is met by solving it for one input component per trial.
#pragma once

#include "proofs/identity/suite.hpp"
#include "proofs/judge/verdict.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mathc::proofs {

/// Values of all of an identity's input bindings, in declaration order.
using point = std::vector<input_value>;

/// Relative difference of the sides above which a trial fails. Rounding can never make a refutation: every
/// failure is checked exactly (proofs/exact/exact.hpp) before it is reported.
inline constexpr double trial_tolerance = 1e-9;
/// The same where a `given` condition was met by solving for a component: the solution's rounding is amplified.
inline constexpr double given_tolerance = 1e-6;

enum class check { holds, fails, undefined };

struct point_check {
  check outcome = check::undefined;
  double error = 0;    ///< |LHS - RHS| / max(|LHS|, |RHS|)
  std::string reason;  ///< why it is undefined: "qinv: [0 0 0 0] is not invertible (sumsq is 0)"
  double difference = 0;  ///< |LHS - RHS|, the norm of the difference (the HTML report's plots)
};

/// The identity at one point, numerically. Errors that do not depend on the point (a shape mismatch, an
/// undefined name) are thrown.
point_check check_at(const identity& id, const point& p);
/// The same at each of `points`, evaluated as one batch.
std::vector<point_check> check_points(const identity& id, const std::vector<point>& points);

/// Whether `id`'s `given` condition holds at each of `points` in doubles, its sides equal to the last bit (at
/// small integers, doubles are exact): a pre-screen, for exact_at to decide. All true without a condition.
std::vector<bool> on_condition_in_doubles(const identity& id, const std::vector<point>& points);

struct trial_outcome {
  trial_record record;          ///< what a verdict reports of them
  std::vector<point> failures;  ///< the first few points where it failed, in the order found
};

/// `count` random trials drawn from `seed`. Errors that do not depend on the inputs are thrown.
trial_outcome run_trials(const identity& id, std::size_t count, std::uint64_t seed);

/// A seed for one identity: the run's seed mixed with the identity's `suite.name`, so an identity's inputs
/// do not depend on which others run, or in which order.
std::uint64_t identity_seed(std::uint64_t run_seed, const identity& id);

}  // namespace mathc::proofs
