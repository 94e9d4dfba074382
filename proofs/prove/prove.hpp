// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/prove/prove.hpp: the symbolic proof of an identity. LHS - RHS over symbolic inputs, normal()ised, its square
// roots made polynomial (proofs/prove/roots.hpp). Without `given`, it holds when each component's numerator vanishes;
// with `given`, when each vanishes on the condition's real zero set (a case split, proofs/prove/variety.hpp). Every such
// proof is then checked by exact evaluation at random integer points (on each component of the condition,
// proofs/exact/exact_points.hpp); a disagreement is an error, never a verdict. A residual that does not vanish is
// factored: a factor common to every component, free of roots, not definite, and with an exact point on it where
// the identity is defined (and so holds), is a condition under which the identity holds.
// What each outcome means and how it is earned: docs/verdicts.md.
#pragma once

#include "proofs/identity/options.hpp"
#include "proofs/identity/suite.hpp"
#include "proofs/judge/verdict.hpp"

#include <optional>
#include <string>
#include <vector>

namespace mathc::proofs {

struct proof {
  enum class status {
    zero,     ///< LHS - RHS is 0 wherever it is defined (with `given`: at every real point of the condition),
              ///< and the exact second check agreed
    nonzero,  ///< it is not: a rational residual, or an exact counterexample in `counter`
    unknown,  ///< neither was shown: roots whose signs were not settled, a condition not decided
    error,    ///< not evaluated symbolically, a condition with no real point, or the second check disagreed:
              ///< `failure` says which
    declined, ///< not expanded, as the expansion would be too large (a step::declined says how large): exact
              ///< random points decide instead
  };
  status outcome = status::error;
  method how = method::symbolic;               ///< or case_split, with `given`
  std::vector<std::string> residual;           ///< non-zero components of LHS - RHS, `[3] = -2*U3`
  std::vector<condition_factor> condition_factors;  ///< the factors of the condition, each in full
  std::optional<counterexample> counter;       ///< exact; with `given`, on the condition
  std::optional<proofs::failure> failure;      ///< why, for error
  std::vector<proof_step> steps;               ///< the second check, what was not decided, factors not taken

  /// The condition: its factors joined by ` * `, or nullopt.
  std::optional<std::string> condition() const;
};

/// The proof stage. A rational residual estimated (proofs/prove/degree.hpp) to have more than `max_terms` terms is not
/// expanded: the proof is `declined`.
proof prove(const identity& id, double max_terms = run_options{}.max_terms);

}  // namespace mathc::proofs
