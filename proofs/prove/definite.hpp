// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/prove/definite.hpp: whether a polynomial can vanish on the reals, judged from its terms alone. It decides which
// factors of a residual are conditions and which conditions have no real point.
// Method and limits: docs/verdicts.md, "Conditions".
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <vector>

namespace mathc::proofs {

enum class sign_form {
  indefinite,    ///< anything else: it may vanish on a large set, or nowhere the terms show
  semidefinite,  ///< c1*m1 + c2*m2 + ... with every c of one sign and every m a product of even powers: it vanishes
                 ///< only where each monomial does, where inputs are 0 (U0^2+U1^2, -U0^2*V0^2-U1^2)
  definite,      ///< never 0 on the reals: a non-zero constant, or a semidefinite sum plus a constant of its sign
                 ///< (U0^2+U1^2+1, -S0^2-2)
};

/// The form of `f`, a polynomial with rational coefficients (expanded here).
sign_form form_of(const GiNaC::ex& f);

/// When `g`, as written, is a sum of terms of one sign, each a rational times a product of even powers (of inputs,
/// or of polynomials: (U0 - U1)^2 + (U2 - 1)^2, sumsq(U), (k^2 - 2)^2): on the reals g = 0 exactly where every term
/// is 0, and a term is 0 where one of its bases is. The conditions that say so, one per term, the product of its
/// bases; nullopt for any other g.
std::optional<std::vector<GiNaC::ex>> vanishing_parts(const GiNaC::ex& g);

}  // namespace mathc::proofs
