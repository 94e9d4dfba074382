// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/judge/evidence.hpp: what a verdict rests on, as typed records: the trials, exact random points, a
// counterexample, the factors of a condition, each step of the proof that checked or failed to decide something,
// and why a verdict is an error. The engine writes no sentences: the reporters word these, each for its format
// (cli/evidence_text.hpp), and the JSON report carries every figure as a number (proofs/judge/evidence_json.hpp).
#pragma once

#include <complex>
#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace mathc::proofs {

/// One input's value: its components, 1 for a real or complex, 4 for a quat or cquat.
struct input_value {
  std::string name;
  bool complex = false;
  std::vector<std::complex<double>> components;
  /// The exact value of each component where one is not a double (`1/3`, `sqrt(2)`: a point solved onto a
  /// condition); empty when the doubles are the values.
  std::vector<std::string> exact;
};

/// The two sides at a counterexample, each element exactly (`-2`, `1/3`, `3i/4`), and each side and LHS - RHS to
/// 6 significant digits, for the reader of a long rational.
struct sides_at {
  std::vector<std::string> lhs, rhs;
  std::vector<std::string> lhs_decimal, rhs_decimal, difference_decimal;
};

struct counterexample {
  std::vector<input_value> inputs;      ///< shrunk
  std::vector<input_value> first_found; ///< as the random search found it, before shrinking
  std::vector<std::string> difference;  ///< LHS - RHS at the shrunk inputs, exact, each component
  bool exact = false;                   ///< the difference was computed in exact rational arithmetic
  std::string replay;                   ///< a token for `--replay` that goes straight to the shrunk inputs
  sides_at sides;                       ///< LHS and RHS there; empty for a counterexample not checked exactly
};

/// One factor of a condition, where LHS - RHS vanishes.
struct condition_factor {
  std::string text;     ///< the polynomial in full, as `expand` prints it: `U0^2+U1^2-V0^2-V1^2`
  std::size_t terms = 1;
  /// The same in Math-c, as a report shows it: `sumsq(U) - sumsq(V)` for a difference of norms, else with the
  /// components as Math-c names them, `U(0)^2+U(1)^2-1`; empty when that is the text (real inputs only).
  std::string reading;

  friend bool operator==(const condition_factor&, const condition_factor&) = default;
};

/// The numeric trials, in doubles.
struct trial_record {
  std::size_t run = 0;                ///< inputs where the identity was defined and evaluated
  std::size_t skipped = 0;            ///< inputs where it was undefined (division by zero, not invertible)
  std::string skip_reason;            ///< the evaluator's reason at the first of them
  std::size_t unsatisfiable = 0;      ///< inputs drawn without a real solution of the `given` condition
  bool condition_unsolvable = false;  ///< the condition could be solved for no input component: none drawn
  double max_error = 0;               ///< the largest relative difference where it held
  std::size_t false_alarms = 0;       ///< failures that the exact check showed to be rounding
  std::string replayed;               ///< with --replay, the inputs evaluated (those the identity uses), as its token

  friend bool operator==(const trial_record&, const trial_record&) = default;
};

/// Exact evaluation at random points, Maple's testeq: LHS - RHS was 0 at each. A non-zero numerator of degree d
/// vanishes at k points drawn from S with probability at most (d/|S|)^k (Schwartz-Zippel).
struct exact_points {
  std::size_t points = 0;  ///< where the identity was defined
  std::size_t range = 0;   ///< integers drawn from [-range, range]
  bool fractions = false;  ///< each then divided by 2, 4 or 8
  std::optional<std::size_t> degree;  ///< the residual's degree bound (proofs/prove/degree.hpp), where it has one

  std::size_t set_size() const { return 2 * range + 1; }
  /// The degree the bound uses: at least 1, as a bound of 0 is true but reads as certainty.
  std::optional<std::size_t> bound_degree() const;
  /// (d/|S|)^k, at most 1; none without a degree bound, as a residual that is not rational has no such bound.
  std::optional<double> error_probability() const;

  friend bool operator==(const exact_points&, const exact_points&) = default;
};

/// How a verdict was reached.
enum class method {
  none,          ///< by nothing: an error before any evidence
  replay,        ///< the replayed inputs alone
  trials,        ///< the trials: a counterexample they found, checked exactly, or no proof and no exact points
  symbolic,      ///< LHS - RHS taken symbolically: shown to be 0, or its residual and factors
  case_split,    ///< the residual shown to vanish on the `given` condition's real points (proofs/prove/variety.hpp)
  exact_points,  ///< exact evaluation at random points, where no proof finished
};

/// The steps of the proof and the judge that a verdict reports: what was checked, and what stayed undecided.
namespace step {

/// The proof was not tried in full: its residual is too large (proofs/prove/degree.hpp estimates it).
struct declined {
  enum class reason {
    case_split,   ///< a case split on a condition needs the residual whole
    far_too_large,///< the estimate is more than a thousand times --max-terms: not even expanded
    too_large,    ///< the expansion passed --max-terms
    not_factored, ///< not shown to be 0, and too large to factor
  } why = reason::too_large;
  std::optional<double> estimated_terms;
  double max_terms = 0;
  friend bool operator==(const declined&, const declined&) = default;
};
/// The exact second check of a proof agreed, at `points` random points.
struct checked {
  std::size_t points = 0;
  bool on_condition = false;
  friend bool operator==(const checked&, const checked&) = default;
};
/// The second check found no real point of the condition where the identity is defined: the proof proves nothing.
struct unchecked {
  friend bool operator==(const unchecked&, const unchecked&) = default;
};
/// Certified arithmetic could not decide whether a constant part of LHS - RHS is 0.
struct undecided_constant {
  std::optional<std::size_t> component;  ///< for a quaternion residual
  std::string constant;                  ///< exactly
  std::string approximately;             ///< its decimals
  friend bool operator==(const undecided_constant&, const undecided_constant&) = default;
};
/// The residual has square roots whose signs did not settle whether it is 0.
struct unsettled_roots {
  friend bool operator==(const unsettled_roots&, const unsettled_roots&) = default;
};
/// The residual was not shown to vanish on the `given` condition; it is 0 at `points` exact points of it (none:
/// no real point of it was found where the identity is defined).
struct not_shown_on_condition {
  std::size_t points = 0;
  friend bool operator==(const not_shown_on_condition&, const not_shown_on_condition&) = default;
};
/// A factor of the residual not taken as a condition: no point of it was found where the identity is defined.
struct rejected_factor {
  condition_factor factor;
  friend bool operator==(const rejected_factor&, const rejected_factor&) = default;
};
/// A step of GiNaC, CLN or FLINT failed; the trials and exact points decide instead.
struct proof_stopped {
  std::string reason;
  friend bool operator==(const proof_stopped&, const proof_stopped&) = default;
};
/// The residual is not 0, and no exact counterexample was found.
struct residual_without_counterexample {
  friend bool operator==(const residual_without_counterexample&, const residual_without_counterexample&) = default;
};
/// Every trial in doubles was undefined where the exact values are defined: the verdict is about the exact values.
struct undefined_in_doubles {
  friend bool operator==(const undefined_in_doubles&, const undefined_in_doubles&) = default;
};
/// The work stopped before the proof finished (`timed out after 7.5 s`, a worker killed by a signal): the verdict
/// is what was found before.
struct stopped {
  std::string why;
  friend bool operator==(const stopped&, const stopped&) = default;
};

}  // namespace step


/// Why a verdict is `error`; or, in a step::proof_failed, why the proof failed where other evidence decided.
struct failure {
  enum class kind {
    evaluation,                ///< the identity cannot be evaluated: `detail` is the message, `result::diagnostic`
                               ///< its place (a shape mismatch, an undefined name)
    stopped,                   ///< the work stopped before any verdict: a time or memory limit, a worker that died
                               ///< or sent back no result; `detail` says which
    undefined_everywhere,      ///< undefined at every input tried
    undefined_at_exact_points, ///< defined at no exact point: what the trials in doubles found is rounding
    condition_without_real_points, ///< `detail`, a polynomial of the `given` condition, is never 0
    unsound_proof,             ///< the exact second check found LHS - RHS non-zero (the result's counterexample)
    unsound_factor,            ///< the factor `detail` divides the residual, which is `values` where it is 0
    proof_contradicted,        ///< the proof says 0 and an exact counterexample says not
  } what = kind::evaluation;
  std::string detail;
  std::vector<std::string> values;

  friend bool operator==(const failure&, const failure&) = default;
};

namespace step {
/// The proof failed (`what` says how), and the trials or exact points decided.
struct proof_failed {
  proofs::failure what;
  friend bool operator==(const proof_failed&, const proof_failed&) = default;
};
}  // namespace step

using proof_step = std::variant<step::declined, step::checked, step::unchecked, step::undecided_constant,
                                step::unsettled_roots, step::not_shown_on_condition, step::rejected_factor,
                                step::proof_stopped, step::proof_failed, step::residual_without_counterexample,
                                step::undefined_in_doubles, step::stopped>;

}  // namespace mathc::proofs
