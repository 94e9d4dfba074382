// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/prove.hpp: the symbolic proof of an identity. LHS - RHS over symbolic inputs, normal()ised; square roots
// of non-constants (from unitV, heronf, sqrt) become new symbols t with t^2 = f, reduced by pseudo-division, so
// they cannot defeat the test for 0. A non-zero residual is factored: a non-constant factor common to every
// component's numerator is the condition under which the identity holds. A factor that vanishes only on a
// small set, a sum of squares such as sumsq(U), is not a condition.
#pragma once

#include "proofs/suite.hpp"

#include <optional>
#include <string>
#include <vector>

namespace mathc::proofs {

struct proof {
  enum class status {
    zero,        ///< LHS - RHS is identically 0 (with `given`: wherever the condition holds)
    nonzero,     ///< it is not; `residual` says what is left
    error,       ///< the identity could not be evaluated symbolically; `message` says why
  };
  status outcome = status::error;
  std::vector<std::string> residual;     ///< non-zero components of LHS - RHS, `[3] = -2*U3`
  std::optional<std::string> condition;  ///< the common factor, `U3`, `sumsq(A1) - sumsq(A2)`
  std::string message;
};

proof prove(const identity& id);

/// One line per field, for the child process that runs a proof to send it to its parent.
std::string serialize(const proof& p);
proof deserialize(const std::string& text);

}  // namespace mathc::proofs
