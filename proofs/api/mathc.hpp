// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/api/mathc.hpp, installed as <mathc/mathc.hpp>: the façade for embedding mathc-verify in a program:
// evaluate Math-c, decide an identity, expand an expression (docs/api.md). Link mathc::proofs.
#pragma once

#include "core/lang/error.hpp"          // mathc::error, what every function here throws
#include "proofs/identity/options.hpp"  // proofs::run_options: trials, seed, time limit of decide()

#include <complex>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace mathc {

/// A Math-c value: a scalar (1x1), a quaternion (1x4), a column, a matrix; its elements in row-major order.
class value {
 public:
  value(std::size_t rows, std::size_t cols, std::vector<std::complex<double>> elements)
      : rows_(rows), cols_(cols), elements_(std::move(elements)) {}
  std::size_t rows() const { return rows_; }
  std::size_t cols() const { return cols_; }
  /// The elements as doubles, `[1 2 3 4]` as {1, 2, 3, 4}; a mathc::error if one has an imaginary part.
  std::vector<double> components() const;
  /// The elements as complex numbers, `[1+2i 0 0 0]` as {(1,2), 0, 0, 0}.
  const std::vector<std::complex<double>>& complex_components() const { return elements_; }
  /// As Math-c prints it, to 6 significant digits: `[0.0333333 -0.0666667 -0.1 -0.133333]`.
  std::string to_string() const;

 private:
  std::size_t rows_, cols_;
  std::vector<std::complex<double>> elements_;
};

/// Runs Math-c statements, `q = [1 2 3 4]; qinv(q)`, in a fresh session and returns the value the last printing
/// statement prints. A parse or evaluation error, or statements that print nothing, throw a mathc::error whose
/// what() is the diagnostic with its place and a caret.
value evaluate(const std::string& statements);

/// One input of a counterexample: `U` and its components, 4 for a quaternion, 1 for a real or complex.
struct input {
  std::string name;
  std::vector<std::complex<double>> components;
};

/// What decide() found; docs/verdicts.md says what each verdict means.
struct decision {
  std::string verdict;  ///< proved, refuted, conditional, numeric (no proof, no counterexample) or error
  bool holds = false;   ///< proved, or numeric: nothing found against it
  std::vector<input> counterexample;  ///< the shrunk inputs where LHS != RHS; empty without a counterexample
  std::vector<std::string> difference;  ///< LHS - RHS there, exactly, each component: {"0", "2", "0", "0"}
  std::string replay;     ///< the counterexample as text, `U=0,1,0,0;V=0,0,1,0`, as `prove --replay` takes it
  std::string condition;  ///< for `conditional`: where it holds, `U3 * V0 = 0` (each factor = 0)
  std::string error;      ///< for `error`: why, with its place when it has one
};

/// Decides `LHS == RHS` (or `LHS == RHS given P == Q`) over the inputs `vars` declares, `U V : quat; k : real`,
/// with the engine of `mathc-verify prove` and its defaults (the seed proofs::default_seed, 1000 trials, 10 s).
/// A statement or declarations that do not parse throw a mathc::error.
decision decide(const std::string& identity, const std::string& vars, const proofs::run_options& options = {});

/// Each component of `expression` over the symbolic inputs `vars` declares, expanded, as `mathc-verify expand`
/// prints it: `[0] = U0*V0-U1*V1-U2*V2-U3*V3` and a line for each other component.
std::string expand(const std::string& expression, const std::string& vars);

}  // namespace mathc
