// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/degree.hpp: a bound on the degree of LHS - RHS, read off the syntax, for the Schwartz-Zippel bound of
// exact random evaluation: a non-zero polynomial of degree d vanishes at a uniform random point of S^n with
// probability at most d/|S|.
#pragma once

#include "proofs/suite.hpp"

#include <cstddef>
#include <optional>

namespace mathc::proofs {

/// The degree of the numerator of LHS - RHS, over all input components, once every element is written over
/// one common denominator; nullopt where the identity is not rational (sqrt, unitV, heronf, abs, cos, sin, a
/// matrix inverse, a user function), where no such bound holds.
std::optional<std::size_t> numerator_degree_bound(const identity& id);

}  // namespace mathc::proofs
