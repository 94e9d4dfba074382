// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/definite.hpp: whether a polynomial can vanish on the reals, judged from its terms alone. It decides which
// factors of a residual are conditions and which conditions have no real point.
// Method and limits: docs/verdicts.md, "Conditions".
#pragma once

#include <ginac/ginac.h>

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

}  // namespace mathc::proofs
