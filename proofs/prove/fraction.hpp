// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/prove/fraction.hpp: a rational expression over a common denominator without a single gcd. normal() cancels
// every gcd to find the coprime numerator, and in a proof that is most of the time: to learn that a residual is 0,
// any numerator over any denominator does. The terms are brought over the product of their denominators' factors,
// each to the highest power a term has it, so a factor shared by all the terms is not multiplied in twice.
#pragma once

#include <ginac/ginac.h>

#include <optional>

namespace mathc::proofs {

/// N and D, polynomials in the symbols of `e` and in its other atoms (a function, a power with an exponent that is
/// not an integer: each taken as a symbol of its own), with e = N/D wherever D is not 0: D the product of its
/// factors, N not expanded (to be expanded by FLINT, proofs/prove/polynomial.hpp). Nullopt when a factor of the
/// denominator is seen to be the zero polynomial (a small one is expanded): e is then nowhere defined. A large
/// one is not expanded, and the exact check of a proof finds no point where e is defined.
struct common_fraction {
  GiNaC::ex numerator, denominator;
};
std::optional<common_fraction> over_common_denominator(const GiNaC::ex& e);

}  // namespace mathc::proofs
