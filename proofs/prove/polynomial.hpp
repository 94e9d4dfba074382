// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/prove/polynomial.hpp: the gcd and the factors of polynomials with rational coefficients, computed by FLINT's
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

/// `e` expanded by FLINT (fmpq_mpoly), the shared subexpressions of its tree computed once, and stopped as soon
/// as a sum, product or power in it has more than `max_terms` terms (a partial sum or product, which depends on the
/// operands' order, only at 64 times that): an exact answer to whether the expansion is small,
/// where an estimate can only bound it. What is not a sum, a product, a rational number or a positive integer
/// power (a function, a root, 1/x) is an unknown of its own, so that 0 is found only where it is 0 whatever
/// their values.
struct polynomial_expansion {
  enum class status {
    expanded,        ///< `value` is e expanded
    too_large,       ///< a step had more than max_terms terms
    not_polynomial,  ///< e has a complex number in it
  };
  status outcome = status::not_polynomial;
  GiNaC::ex value;
};
polynomial_expansion expand_polynomial(const GiNaC::ex& e, std::size_t max_terms);

/// What a failed allocation inside FLINT or GMP (and so Arb and Calcium) calls, from now on. An exception cannot
/// unwind through their C frames safely, so a worker process ends itself there, reporting the memory limit
/// (proofs/run/worker.cpp); without a handler, std::bad_alloc is thrown, the best that can be done.
void on_allocation_failure(void (*handler)());

}  // namespace mathc::proofs
