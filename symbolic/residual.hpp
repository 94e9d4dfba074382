// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/residual.hpp: the residual LHS - RHS of an identity, each component in GiNaC's normal form, and the
// test for an identity that holds everywhere (every component of the residual is 0).
// Verdicts built on it: docs/verdicts.md.
#pragma once

#include "symbolic/certified.hpp"
#include "symbolic/quat.hpp"

#include <optional>

namespace mathc::sym {

/// normal(lhs_k - rhs_k) for each component k: a rational function with coprime numerator and denominator,
/// 0 exactly where the component identity holds for every value of the symbols.
GiNaC::ex residual(const GiNaC::ex& lhs, const GiNaC::ex& rhs);
complex residual(const complex& lhs, const complex& rhs);
quat residual(const quat& lhs, const quat& rhs);
cquat residual(const cquat& lhs, const cquat& rhs);

/// True when `x` is 0 and that is shown: identically (is_zero) when it has symbols, certified when it has none
/// (is_zero_constant). An undecided constant is not 0 here: the general formula it chooses holds either way.
bool is_exactly_zero(const GiNaC::ex& x);

/// True when every component normal()s to 0: the value is identically zero. A component that is a number other
/// than 0 at one rational point is decided there, without normal(). A component free of symbols is decided by
/// is_zero_constant (sqrt(8)/2 - sqrt(2) is 0); one it cannot decide is a domain error naming it, which refuses
/// the value at that point: a division by it is neither made nor called a division by zero.
bool is_zero(const GiNaC::ex& x);
bool is_zero(const complex& z);
bool is_zero(const quat& u);
bool is_zero(const cquat& a);

}  // namespace mathc::sym
