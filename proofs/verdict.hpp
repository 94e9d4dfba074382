// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/verdict.hpp: what the engine decides about an identity, and the evidence it shows.
// What each verdict means and the evidence that earns it: docs/verdicts.md.
#pragma once

#include "core/lang/diagnostic.hpp"

#include <complex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mathc::proofs {

/// What the suite's author expects, `holds` or `fails`. The engine never reads it to decide.
enum class expectation { holds, fails };

enum class verdict {
  proved,       ///< a symbolic argument that it holds wherever defined (on the `given` condition's real points),
                ///< confirmed by exact evaluation at random points
  refuted,      ///< an exact counterexample (exactly on the `given` condition)
  conditional,  ///< an exact counterexample, and a root-free factor of the residual where it holds, with a point
  numeric,      ///< no counterexample, and no proof: the evidence is said in the message
  error,        ///< nothing can be said: shape mismatch, undefined everywhere, a condition without real points,
                ///< or a proof that its exact check contradicted
};

const char* to_string(expectation e);
const char* to_string(verdict v);

/// `holds` is met by proved (and, weaker, numeric); `fails` by refuted or conditional.
bool meets(verdict v, expectation e);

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

  friend bool operator==(const condition_factor& a, const condition_factor& b) {
    return a.text == b.text && a.terms == b.terms && a.reading == b.reading;
  }
};

struct result {
  std::string suite, name;
  std::string statement;  ///< the identity as written, `U*V == (x0*V)^(U*x0)`
  expectation expected = expectation::holds;
  verdict got = verdict::error;
  std::size_t trials = 0;   ///< numeric trials evaluated
  std::size_t skipped = 0;  ///< trials skipped because the identity was undefined there (division by zero)
  double max_error = 0;     ///< largest relative difference seen in the trials that held
  double seconds = 0;
  std::optional<counterexample> counter;
  std::vector<std::string> residual;  ///< non-zero components of the symbolic LHS - RHS
  std::optional<std::string> condition;            ///< the factors' texts joined by ` * `
  std::vector<condition_factor> condition_factors;  ///< the text report shows readings and shortens long ones
  std::optional<std::string> message;  ///< an error's reason, or a note (unproved, could not satisfy `given`)
  /// The limit that cut the decision short (`timed out after 7.5 s`, the memory limit): a verdict that may differ
  /// on a faster or less loaded machine. A baseline comparison reports its change as undecided, not a regression.
  std::optional<std::string> limit;
  /// For an error at a node of the identity (a shape mismatch, an undefined call): the message at its place.
  std::optional<lang::diagnostic> diagnostic;

  bool ok() const { return meets(got, expected); }
  /// One line of evidence: `proved`, `refuted: U=[0 0 0 1] gives [...]`, `conditional: holds when U3 = 0`.
  std::string evidence() const;
};

/// Counts of a run. `ok + unexpected + errors == total`: `unexpected` leaves out the `error` verdicts, which are
/// counted in `errors`. `unproved` counts the `numeric` verdicts, which meet `holds` without a proof.
struct summary {
  std::size_t total = 0, ok = 0, unexpected = 0, errors = 0, unproved = 0;
};
summary summarize(const std::vector<result>& results);

/// `U=[0 0 0 1]`: an input as Math-c prints it (core/format.hpp). A real is `2`, a complex `1+2i`.
std::string format_input(const input_value& v);
/// `U=[0 0 0 1] V=[0 1 0 0]`.
std::string format_inputs(const std::vector<input_value>& inputs);

/// `U=[1 0 0 0] V=[0 1 0 0] gives lhs - rhs = [2 0 0 0]`: the shrunk inputs and LHS - RHS there (a scalar
/// without brackets; `≈ [...]` after a long rational); `(not checked exactly)` after it when the difference was
/// not computed in exact arithmetic.
std::string format_counterexample(const counterexample& c);

/// `lhs = [0 -1 0 0], rhs = [0 1 0 0]`: the two sides at a counterexample, each with `≈ [...]` after a long
/// rational, on two lines when long; empty when they are not known.
std::string format_sides(const counterexample& c);

/// result::evidence() without the leading verdict: `U=[0 0 0 1] gives [0 2 0 0]`, `holds when U3 = 0`.
std::string evidence_detail(const result& r);

/// `U(3) * (U(1)-U(2)) = 0`: a conditional's condition as the text reports show it, each factor as its reading
/// where it has one, a factor of more than 16 terms named (`F1`) rather than printed.
std::string shown_condition(const result& r);

/// `suite.name`, the key of a result in a baseline and what `--filter` matches.
std::string qualified_name(const result& r);

}  // namespace mathc::proofs
