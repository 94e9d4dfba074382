// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/judge/verdict.hpp: what the engine decides about an identity, with its evidence (proofs/judge/evidence.hpp).
// What each verdict means and the evidence that earns it: docs/verdicts.md.
#pragma once

#include "core/lang/diagnostic.hpp"
#include "proofs/judge/evidence.hpp"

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
  numeric,      ///< no counterexample, and no proof: trials, exact points and the undecided steps are the evidence
  error,        ///< nothing can be said: shape mismatch, undefined everywhere, a condition without real points,
                ///< or a proof that its exact check contradicted
};

const char* to_string(expectation e);
const char* to_string(verdict v);

/// `holds` is met by proved (and, weaker, numeric); `fails` by refuted or conditional.
bool meets(verdict v, expectation e);

struct result {
  std::string suite, name;
  std::string statement;  ///< the identity as written, `U*V == (x0*V)^(U*x0)`
  /// Where the identity is written, for the links of a CI report: its suite file as named and its line (1-based);
  /// empty and 0 for an identity with no file.
  std::string file;
  std::size_t line = 0;
  expectation expected = expectation::holds;
  verdict got = verdict::error;
  method how = method::none;
  trial_record trials;
  std::optional<exact_points> points;  ///< where exact random points are evidence
  double seconds = 0;
  std::optional<counterexample> counter;
  std::vector<std::string> residual;  ///< non-zero components of the symbolic LHS - RHS
  std::optional<std::string> condition;            ///< the factors' texts joined by ` * `
  std::vector<condition_factor> condition_factors;  ///< the text report shows readings and shortens long ones
  std::vector<proof_step> steps;  ///< what the proof checked, and what it left undecided
  std::optional<proofs::failure> failure;  ///< why, for an `error`
  /// The limit that cut the decision short (`timed out after 7.5 s`, the memory limit): a verdict that may differ
  /// on a faster or less loaded machine. A baseline comparison reports its change as undecided, not a regression.
  std::optional<std::string> limit;
  /// For an error at a node of the identity (a shape mismatch, an undefined call): the message at its place.
  std::optional<lang::diagnostic> diagnostic;

  /// `run --strict`: a `holds` identity must be proved; `numeric`, no counterexample and no proof, does not meet it.
  bool strict = false;

  bool ok() const { return meets(got, expected) && !(strict && got == verdict::numeric); }
  /// The first step of kind S, if any.
  template <class S>
  const S* find_step() const {
    for (const auto& s : steps)
      if (const S* found = std::get_if<S>(&s)) return found;
    return nullptr;
  }
};

/// Counts of a run. `ok + unexpected + errors == total`: `unexpected` leaves out the `error` verdicts, which are
/// counted in `errors`. `unproved` counts the `numeric` verdicts, which meet `holds` without a proof.
struct summary {
  std::size_t total = 0, ok = 0, unexpected = 0, errors = 0, unproved = 0;
};
summary summarize(const std::vector<result>& results);

/// `suite.name`, the key of a result in a baseline and what `--filter` matches.
std::string qualified_name(const result& r);

}  // namespace mathc::proofs
