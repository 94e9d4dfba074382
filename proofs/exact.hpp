// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/exact.hpp: an identity evaluated exactly at a point: the inputs as the rationals their doubles are, and
// GiNaC/CLN arithmetic, so rounding can never refute a true identity.
#pragma once

#include "proofs/suite.hpp"
#include "proofs/trial.hpp"

#include <string>
#include <vector>

namespace mathc::proofs {

struct exact_result {
  bool defined = true;                  ///< false when the identity is undefined there (not invertible, ...)
  bool zero = false;                    ///< LHS - RHS is exactly 0
  std::vector<std::string> difference;  ///< LHS - RHS, each element printed exactly (`-2`, `1/3`, `3*i`)
  std::string reason;                   ///< why it is undefined
};

/// LHS - RHS at `p`, exactly. Square roots of rationals stay exact (GiNaC's sqrt(2)); a difference that does
/// not normalise to 0 but evaluates below 1e-40 of its scale at 60 digits is taken as 0.
exact_result exact_at(const identity& id, const point& p);

}  // namespace mathc::proofs
