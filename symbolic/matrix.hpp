// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/matrix.hpp: the matrix of an expression linear in one input, EXPR = M·V, as `mathc-verify matrix`
// prints it: the left- and right-multiplication matrices of `*` and `^`, the sign flips x0*V and U*x0.
// Command: docs/expand.md, "matrix".
#pragma once

#include "core/lang/error.hpp"
#include "symbolic/print.hpp"
#include "symbolic/symbolic_backend.hpp"

#include <ginac/ginac.h>

#include <exception>
#include <string>
#include <vector>

namespace mathc::sym {

/// M with EXPR = M·V. A row per real part of the result (`[0]`..`[3]`; for a complex result `re[0]`..`re[3]`,
/// then `im[0]`..`im[3]`: the real and imaginary parts stacked), a column per symbol of V (`V0`..`V3`;
/// `Vr0`..`Vr3`, `Vi0`..`Vi3` for a cquat). So a complex quaternion map is 8x8.
struct linear_map {
  std::vector<std::string> row_labels, column_labels;
  std::vector<std::vector<GiNaC::ex>> entries;  ///< entries[row][column], each normal()ised
};

/// The matrix of `v`, the value of the expression `what`, with respect to `wrt`: the derivative of each
/// component by each of wrt's symbols. Linearity is checked structurally and exactly (normal() and expand(), no
/// numbers): each component, in normal form N/D, has a denominator D free of V's symbols and a numerator N that
/// is a polynomial in them (no abs, sqrt, sin, cos, power with an exponent in V: not even one whose derivative
/// is constant on part of the space), of degree at most 1 and 0 at V = 0.
/// !!! Throws a mathc::error, "WHAT is not linear in V: ...", naming the component and the reason: it has no value
/// at V = 0, it divides by an expression in V, it is not a polynomial in V (naming the part that is not), it is
/// not 0 at V = 0, or it has a non-zero second derivative by two of V's symbols.
/// !!! Throws an error of kind `domain`, "division by zero in component [r]", when a component has no value GiNaC
/// can compute: expanding it divides by zero (`0^(V1-1)` is `0^V1 * 0^-1`) or meets 0^0. The message is ours
/// (symbolic_failure()), never GiNaC's.
linear_map matrix_of(const sym::symbolic_backend::value& v, const variable& wrt, const std::string& what);

/// What GiNaC's exception `e` means, in our words and without GiNaC's function names: "division by zero" for
/// `power::eval(): division by zero` (and any other division by zero or pole), "0^0 is undefined" for
/// `pow(0,0) is undefined`; otherwise its message without the `class::function(): ` prefix.
std::string symbolic_failure(const std::exception& e);

/// The matrix as a table, the column labels on the first line and each row's label before it; entries right
/// aligned, in GiNaC syntax, their terms in print()'s order.
std::string to_text(const linear_map& m, const std::vector<variable>& variables);
/// A `bmatrix` (amsmath).
std::string to_latex(const linear_map& m, const std::vector<variable>& variables);

}  // namespace mathc::sym
