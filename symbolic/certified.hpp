// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/certified.hpp: every decision the engine takes about a constant (an expression free of symbols:
// sqrt(8)/2 - sqrt(2), cos(1)^2 + sin(1)^2 - 1, (1 + sqrt(2)*1e-150)^(1e150 + 0.5)): is it 0, what is its sign, is
// it an integer. Each answer is certified or is "undecided"; none is read from a floating-point value.
//
// How, cheapest first:
//   1. a rational number (GiNaC numeric) is decided exactly;
//   2. interval (ball) arithmetic with Arb at rising precision: a ball that excludes 0 decides "not 0" and the
//      sign, rigorously, up to max_precision_bits;
//   3. exact arithmetic with Calcium: an algebraic constant is decided exactly (qqbar, number fields), and so is
//      one built from pi, exp, log, sin and cos where Calcium finds the relation (cos(1)^2 + sin(1)^2 - 1 = 0).
// A constant that is 0 is shown 0 only by 1 or 3; one that no step decides is undecided, never a guess.
// Which constants are decided, and the bounds: docs/verdicts.md, "Constants".
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>

namespace mathc::sym {

/// The precision at which the ball arithmetic stops: 2^14 bits, about 4900 decimal digits.
inline constexpr long max_precision_bits = 1L << 14;

/// True when `x` has no symbol in it.
bool is_constant(const GiNaC::ex& x);

/// The sign of a real constant: -1, 0 or 1, certified. Nullopt when `x` has symbols, is not real, or no step
/// decides it (an inexact float in it, a function Arb and Calcium do not know, a zero Calcium does not recognise).
std::optional<int> sign_of(const GiNaC::ex& x);

/// Whether a constant, real or complex, is 0: certified, nullopt when undecided or when `x` has symbols.
std::optional<bool> is_zero_constant(const GiNaC::ex& x);

/// `p`, a polynomial in its symbols, without the terms whose constant coefficient is certified 0:
/// U3*(sqrt(3 + 2*sqrt(2)) - 1 - sqrt(2)) is 0, which GiNaC's normal() does not see. Expanded.
GiNaC::ex without_zero_coefficients(const GiNaC::ex& p);

/// What is known of a constant used as an index, an exponent or a mode.
struct integer_decision {
  enum class kind { integer, not_integer, undecided } what = kind::undecided;
  GiNaC::numeric value;  ///< the integer, when what == integer
};

/// Whether a real constant is an integer, and which: certified.
integer_decision decide_integer(const GiNaC::ex& x);

/// The double nearest a real constant, from a certified ball narrow to 60 bits (what a report prints beside an
/// exact value: GiNaC's evalf() takes (1 + sqrt(2)*1e-150)^1e150 for 1). Nullopt past a double's range, for a
/// value that is not real, or where no such ball is found by 2048 bits (a 0 written as a cancellation).
std::optional<double> to_double(const GiNaC::ex& x);

/// A few significant digits of a constant, from a certified ball, for messages ("4.11325", "1.12809e+446"); the
/// text of `x` where no ball is found.
std::string approximate(const GiNaC::ex& x);

}  // namespace mathc::sym
