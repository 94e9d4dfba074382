// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/residual.hpp: the residual LHS - RHS of an identity, each component in GiNaC's normal form, and the
// test for an identity that holds everywhere (every component of the residual is 0).
// Verdicts built on it: docs/verdicts.md.
#pragma once

#include "symbolic/quat.hpp"

#include <optional>

namespace mathc::sym {

/// normal(lhs_k - rhs_k) for each component k: a rational function with coprime numerator and denominator,
/// 0 exactly where the component identity holds for every value of the symbols.
GiNaC::ex residual(const GiNaC::ex& lhs, const GiNaC::ex& rhs);
complex residual(const complex& lhs, const complex& rhs);
quat residual(const quat& lhs, const quat& rhs);
cquat residual(const cquat& lhs, const cquat& rhs);

/// The sign of `x`, an expression free of symbols (sqrt(8)/2 - sqrt(2), cos(2)^2 + sin(2)^2 - 1): 0 when it
/// normal()s to 0, exact for a rational, and otherwise read from its values at 60 and at 120 digits when they agree
/// to 6 digits. Nullopt when they do not, which is the rounding of a cancellation that may well be exact (at 60
/// digits 1e45*(cos(2)^2+sin(2)^2-1) is about 1e-15, at 120 about 1e-75), and when x is not a real number.
std::optional<int> sign_of(const GiNaC::ex& x);

/// True when `x` is 0 and that is shown: identically (is_zero) when it has symbols, sign_of(x) == 0 when it has
/// none. Where is_zero takes an undecided constant for 0 (to refuse a division), this takes it for not 0 (to keep
/// the general formula, which holds either way).
bool is_exactly_zero(const GiNaC::ex& x);

/// True when every component normal()s to 0: the value is identically zero. A component that is a number other
/// than 0 at one rational point is decided there, without normal(). A component free of symbols is 0 unless
/// sign_of() shows it is not, so that an unsimplified radical such as sqrt(8)/2 - sqrt(2) divides by zero.
bool is_zero(const GiNaC::ex& x);
bool is_zero(const complex& z);
bool is_zero(const quat& u);
bool is_zero(const cquat& a);

}  // namespace mathc::sym
