// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/conform/inputs.hpp: the calls conform makes of an operator: edge cases (zeros of either sign, units,
// pure quaternions, huge, tiny and subnormal magnitudes, elements null in either complex mode), then random ones.
#pragma once

#include "proofs/conform/operators.hpp"

#include <cstdint>
#include <vector>

namespace mathc::proofs::conform {

/// The edge cases of `id` in `mode` (every pair of edge values for an operator of two arguments), then `random`
/// random calls drawn from `seed`: components from small integers, [-1, 1], and magnitudes 1e-30 to 1e30, now and
/// then one component far larger or a component 0. The same seed gives the same calls.
std::vector<call> inputs_for(op id, quat_mode mode, std::size_t random, std::uint64_t seed);

/// The elements at which the reference is undefined for `id` in `mode` (0 for qinv; a complex quaternion with
/// det(A) = 0 in the default mode, Ar = 0 in the dual one): where an implementation's null behaviour shows.
/// Empty for an operator defined everywhere.
std::vector<call> null_calls(op id, quat_mode mode);

}  // namespace mathc::proofs::conform
