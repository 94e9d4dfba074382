// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/exact/exact.hpp: an identity evaluated exactly at a point: the inputs as the rationals their doubles are (or
// exact values such as 1/3 and sqrt(2), for points on a condition), and GiNaC/CLN arithmetic, so rounding can never
// refute a true identity.
#pragma once

#include "proofs/identity/suite.hpp"
#include "proofs/gather/trial.hpp"
#include "proofs/judge/verdict.hpp"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace mathc::proofs {

struct exact_result {
  bool defined = true;                  ///< false when the identity is undefined there (not invertible, ...)
  bool zero = false;                    ///< LHS - RHS is exactly 0
  bool on_condition = true;             ///< the `given` condition holds there exactly (true without one)
  std::vector<std::string> difference;  ///< LHS - RHS, each element printed exactly (`-2`, `1/3`, `3i/4`)
  std::string reason;                   ///< why it is undefined
  sides_at sides;                       ///< where defined: each side, and the decimals

  /// The point refutes the identity: defined, on the condition, and LHS - RHS not 0.
  bool refutes() const { return defined && on_condition && !zero; }
};

/// LHS - RHS at `p`, exactly. Square roots of rationals stay exact (GiNaC's sqrt(2)); whether a difference is 0
/// is certified (symbolic/certified.hpp), and a point where that is undecided is not defined, its reason saying so.
exact_result exact_at(const identity& id, const point& p);

/// The same at the point where each input component's symbol (sym::symbolic_input's: U0, Ar1, k) has the exact
/// value `values` gives it; a symbol without one is a mathc::error.
exact_result exact_at(const identity& id, const GiNaC::exmap& values);

/// The point `values` as input values: the nearest doubles, and the exact texts where a value is not a double.
point as_point(const identity& id, const GiNaC::exmap& values);

/// Every input component symbol of `id`, in declaration order.
std::vector<GiNaC::ex> input_symbols(const identity& id);

}  // namespace mathc::proofs
