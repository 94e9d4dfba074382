// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/symbolic_backend.hpp: the evaluator's symbolic backend. An element is one complex expression kept as
// two real GiNaC expressions (sym::complex {re, im}; a real-kind value has im == 0), and the algebra is
// symbolic/'s: a quaternion operation takes its four elements as a sym::quat (real kind) or a sym::cquat
// (complex kind). Evaluating over symbols gives the expansion of an expression; over constants (from_numeric),
// its exact value.
// Twin: core/numeric_backend.hpp. Interface: core/lang/evaluate.hpp.
#pragma once

#include "core/lang/ast.hpp"
#include "core/lang/input.hpp"
#include "core/lang/value.hpp"
#include "core/lang/mode.hpp"
#include "symbolic/quat.hpp"

#include <Eigen/Core>
#include <ginac/ginac.h>

#include <array>
#include <complex>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

namespace mathc::sym {

class symbolic_backend {
 public:
  using element = sym::complex;  ///< re + i*im, both real expressions
  using value = lang::basic_value<element>;
  using quat4 = std::array<element, 4>;

  /// The exact value of a literal: the shortest decimal that reads back as the same double, as a rational
  /// (0.1 is 1/10, not the double's dyadic 3602879701896397/36028797018963968), so that `0.1*10` is exactly 1.
  element constant(std::complex<double> c) const;
  /// The exact value of a literal as written (sym::literal_value): 1.00000000000000000001 is not 1.
  element literal(const lang::number& n) const;
  /// GiNaC's Pi, so that cos(pi/6) is sqrt(3)/2; a literal 3.141592653589793 stays the rational it reads as.
  element pi() const { return {GiNaC::Pi, 0}; }
  /// The integer a constant element provably is (symbolic/certified.hpp): 2^60*(sqrt(2)^2 - 2) + 1 is 1, and
  /// 1 + 1e-20 is not an integer. Nullopt when the element has a symbol in it.
  std::optional<double> as_integer(const element& e) const;

  /// The radicands of the real square roots, and the bases of the real fractional powers, of values with symbols
  /// taken so far: each is >= 0 wherever what was evaluated is defined, as a real root of a negative value is a
  /// domain error. A proof's sign arguments use them: k*sqrt(k) >= 0, and sqrt(k)*sqrt(k) is k only for k >= 0.
  const std::vector<GiNaC::ex>& nonnegative() const { return *nonnegative_; }
  /// The divisors with symbols taken so far (a complex one as its |b|^2): each is not 0 wherever what was
  /// evaluated is defined, though GiNaC may have cancelled it (1/U(0) - 1/U(0) is 0).
  const std::vector<GiNaC::ex>& nonzero() const { return *nonzero_; }

  element add(const element& a, const element& b) const;
  element subtract(const element& a, const element& b) const;
  element multiply(const element& a, const element& b) const;
  /// !!! A denominator that normal()s to 0 is a domain error ("division by zero").
  element divide(const element& a, const element& b) const;
  /// `a^b` of scalars. Real kind: GiNaC::pow; a negative constant base with a non-integer constant exponent is a
  /// domain error, as is 0 to a negative constant power. Complex kind: integer constant exponents only (by
  /// repeated complex multiplication, negative through a division), or a real base that is a constant >= 0;
  /// any other complex power is a mathc::error.
  element power(const element& a, const element& b, bool complex) const;
  element negate(const element& a) const;
  quat4 hamilton(const quat4& a, const quat4& b, bool complex, quat_mode mode) const;
  quat4 cb(const quat4& a, const quat4& b, bool complex, quat_mode mode) const;
  quat4 conj(const quat4& a, bool complex) const;

  // The built-ins (core/lang/builtins.inc), over expressions, with the arguments lang::computes gives them.
  element cconj(const element& a, bool) const;
  element real(const element& a, bool) const;
  element imag(const element& a, bool) const;
  /// |a|: sqrt(re^2) when im is 0, sqrt(re^2 + im^2) otherwise.
  element abs(const element& a, bool) const;
  /// Real kind: GiNaC::sqrt, a negative constant being a domain error. Complex kind: only of a constant (the
  /// principal root); a complex root of a symbolic expression is a mathc::error.
  element sqrt(const element& a, bool complex) const;
  /// cos(a+bi) = cos a cosh b - i sin a sinh b,  sin(a+bi) = sin a cosh b + i cos a sinh b.
  element cos(const element& a, bool) const;
  element sin(const element& a, bool) const;
  element unit_v(const element& x, bool complex) const;
  element heronf(const element& a, const element& b, const element& c, bool) const;

  quat4 qinv(const quat4& a, bool complex, quat_mode mode) const;
  quat4 cinv(const quat4& a, bool, quat_mode) const;
  quat4 det(const quat4& a, bool complex, quat_mode) const;
  quat4 unit_v(const quat4& a, bool complex, quat_mode) const;

  element sumsq(const value& v) const;
  element dot(const value& a, const value& b) const;
  /// The inverse and the determinant of a square matrix, through GiNaC::matrix on the entries re + I*im and
  /// split back into real and imaginary parts, each normal()ised.
  /// !!! inv: a determinant that normal()s to 0 is a domain error ("inv: the NxN matrix is singular").
  std::vector<element> inv(const value& square) const;
  element det(const value& square) const;

 private:
  std::shared_ptr<std::vector<GiNaC::ex>> nonnegative_ = std::make_shared<std::vector<GiNaC::ex>>();
  std::shared_ptr<std::vector<GiNaC::ex>> nonzero_ = std::make_shared<std::vector<GiNaC::ex>>();
};

/// The exact rational a literal reads as: the shortest decimal that reads back as the double `x` (1e-150 is
/// 10^-150, 0.1 is 1/10). !!! A NaN or an infinity has no value: a mathc::error.
GiNaC::numeric decimal_value(double x);

/// The exact rational a literal of the source is: the decimal as written (`9007199254740993` is that integer,
/// which no double is; `1.00000000000000000001` is 1 + 10^-20); decimal_value of its double for a number the tool
/// made. `i` is not part of it.
GiNaC::numeric literal_value(const lang::number& n);

/// The symbolic value of the declared variable `name` (docs/suites.md, "Symbols"): a real k is the
/// 1x1 {k, 0}; a complex z the complex 1x1 {zr, zi}; a quat U the 1x4 [U0 U1 U2 U3]; a cquat A the complex 1x4
/// [Ar0+i*Ai0 ... Ar3+i*Ai3]. The symbols come from sym::symbol, so they are those sym::bind substitutes.
/// !!! Names are not checked for clashes: a real `U0` and a quat `U` share a symbol.
symbolic_backend::value symbolic_input(std::string_view name, lang::input_kind kind);

/// Every element with the substitution `m` (from symbols, as sym::bind makes) applied, as sym::subs does but
/// visiting each shared subexpression once: with exact values for all the symbols, the exact value of the
/// expression at that point.
symbolic_backend::value substitute(const symbolic_backend::value& v, const GiNaC::exmap& m);

/// The value as a matrix of doubles (sym::to_numeric of each part, column-major as the value).
/// !!! A value with a symbol left in it is a mathc::error naming the expression.
Eigen::MatrixXcd to_numeric(const symbolic_backend::value& v);

}  // namespace mathc::sym
