// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/polynomial.hpp: the gcd and the factors of polynomials with rational coefficients, computed by FLINT's
// multivariate polynomials (fmpz_mpoly) and handed back as GiNaC expressions. GiNaC's own gcd and factor were
// most of the time of a proof with a condition (a residual of 2000 terms took 25 s to factor); the rest of the
// program sees GiNaC expressions only.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <utility>
#include <vector>

namespace mathc::proofs {

/// The gcd of `a` and `b`, polynomials in symbols with rational coefficients (expanded here), up to a constant
/// factor; nullopt when either is not such a polynomial (a function, a root, a complex coefficient in it).
std::optional<GiNaC::ex> polynomial_gcd(const GiNaC::ex& a, const GiNaC::ex& b);

/// The irreducible factors of `g` over the rationals, each with its multiplicity, up to a constant factor; none
/// for a constant. Nullopt when `g` is not a polynomial in symbols with rational coefficients.
std::optional<std::vector<std::pair<GiNaC::ex, int>>> polynomial_factors(const GiNaC::ex& g);

}  // namespace mathc::proofs
