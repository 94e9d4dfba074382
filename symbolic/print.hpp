// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/print.hpp: expansions of symbolic values, as `mathc-verify expand` prints them: each component
// expanded and collected, in the symbol names of docs/suites.md, with a term order that depends only on the expression
// (GiNaC's own order follows hash values that change from run to run), as text (GiNaC syntax), LaTeX, JSON or
// C. A rational result is shown over one common denominator; a complex one as its real and imaginary parts.
// Symbol names: docs/suites.md, "Symbols". Command: docs/expand.md.
#pragma once

#include "core/lang/input.hpp"
#include "symbolic/symbolic_backend.hpp"

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

namespace mathc::sym {

/// A declared input (`--vars 'U V : quat'`): its symbols come first in the term order, in declaration order,
/// and LaTeX writes them with subscripts.
struct variable {
  std::string name;
  lang::input_kind kind = lang::input_kind::real;
};

/// The names of the symbols of `v`, in docs/suites.md's order: `k`; `zr zi`; `U0..U3`; `Ar0..Ar3 Ai0..Ai3`.
std::vector<std::string> symbol_names(const variable& v);

/// The three printers of one expression. `text` is GiNaC's syntax (`^` for powers, reads back with GiNaC's
/// parser), `latex` uses GiNaC's LaTeX for numbers and constants and `U_{0}` for the symbols, `c` is a C
/// expression of doubles (GiNaC's print_csrc_double for numbers; `U0*U0` for small powers, `pow` otherwise).
/// `math_c` is `text` with each symbol written as Math-c names its input's component, `U(3)`, `real(z)`,
/// `imag(A(0))`: a condition a report prints can be pasted into a `given`.
enum class print_style { text, latex, c, math_c };

/// `x` printed with its terms in a fixed order: by total degree, highest first, then lexicographically by the
/// degree of each symbol (the symbols of `variables` in their order first, any other after them by name), then
/// by text; the factors of a product in the same symbol order.
std::string print(const GiNaC::ex& x, print_style style, const std::vector<variable>& variables);

/// `x` or `-x`, whichever print() writes with a plus on its first term: f = 0 and -f = 0 are one condition, and
/// it prints one way.
GiNaC::ex with_leading_plus(const GiNaC::ex& x, const std::vector<variable>& variables);

/// `x` as `expand` prints one component: expanded, a rational `x` as `(N)/(D)` over its denominator made primitive
/// with a positive leading coefficient, in print()'s term order. The same value prints the same text in every
/// run, whatever form GiNaC's normal() gave it: the residuals of reports print with it.
std::string print_fraction(const GiNaC::ex& x, const std::vector<variable>& variables);

/// How expand presents the components.
struct expand_options {
  std::vector<variable> variables;     ///< the declared inputs, for the term order and the names
  std::optional<std::string> collect;  ///< group by the symbols of this input (`--collect U`)
  bool factor = false;                 ///< factor each numerator and the denominator (`--factor`)
};

/// A value's components, expanded.
struct expansion {
  std::size_t rows = 1, cols = 1;
  bool complex = false;
  /// Column-major as the value. Over `denominator` when it is not 1; otherwise each component whole (when
  /// the denominators could not be combined, each keeps its own).
  std::vector<GiNaC::ex> re, im;
  GiNaC::ex denominator = 1;  ///< the common denominator, its numeric content moved into the numerators
  expand_options options;
};

/// Expands each component of `v`: a polynomial component is expanded, a rational one normal()ised and the
/// numerators put over the least common multiple of the denominators.
/// !!! A `collect` that names no variable of `options.variables` is a mathc::error.
expansion expansion_of(const sym::symbolic_backend::value& v, const expand_options& options);

/// `[0] = U0*V0+U1*V1+U2*V2+U3*V3`, a line per component (`[r,c]` for a matrix; `re[0]`, then `im[0]` lines,
/// for a complex value); a common denominator first, as `d = ...`, and the components as `N/d`.
std::string to_text(const expansion& e);

/// An `align` environment, one row per component, `{[0]} &= ...`, a `d &= ...` row first for a common
/// denominator; needs amsmath.
std::string to_latex(const expansion& e);

/// Each component whole in GiNaC syntax (over the denominator when there is one), and the common denominator's
/// text, empty when there is none: what `expand --format json` writes (cli/json_output.hpp).
struct expansion_texts {
  std::vector<std::string> re, im;  ///< im empty for a real value
  std::string denominator;
};
expansion_texts texts_of(const expansion& e);

/// C statements: `const double d = ...;` for a common denominator and `const double t0 = ...;` for each
/// subexpression that occurs more than once, then `r[0] = ...;` per component (`r_re[k]` and `r_im[k]` for a
/// complex value), column-major.
std::string to_c(const expansion& e);

/// A complete C function `name` of the declared inputs, in their order, with the statements of to_c():
///   double name(const double U[4])                             a real scalar, returned
///   void name(const double U[4], const double V[4], double r[4])  r column-major
/// A real input is `double k`, a complex one `const double z[2]` (real, imaginary), a cquat `const double A[4][2]`;
/// a complex result is `double r[n][2]`.
std::string to_c_function(const expansion& e, const std::string& name);

/// LaTeX of the value as one object named `name`: `name = \begin{pmatrix} ... \end{pmatrix}` (a scalar bare, a
/// common denominator as a fraction before the matrix); needs amsmath.
std::string to_latex_matrix(const expansion& e, const std::string& name);

}  // namespace mathc::sym
