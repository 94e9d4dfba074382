// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/conform/conventions.hpp: which reading of an operator an implementation follows. Each candidate is a
// formula in Math-c (U^V or V^U, the page's cinv or its prose, ...) under a storage order (scalar first or last);
// the readings that agree with the implementation at every random call within the tolerance are its conventions.
// What it does at null elements is recorded apart.
#pragma once

#include "proofs/conform/operators.hpp"
#include "proofs/conform/storage.hpp"

#include <functional>
#include <string>
#include <vector>

namespace mathc::proofs::conform {

/// A candidate reading of an operator, in the scalar-first order: its formula and its value at a call.
struct reading {
  std::string formula;  ///< "V^U (ij = -k)"
  std::function<answer(const call&)> value;
};

/// The candidate readings of `id` in `mode`, the reference's first.
std::vector<reading> readings_of(op id, quat_mode mode);

/// `r`'s answer at `c` as an implementation with storage `s` gives it: its quaternions read and written in that
/// order.
answer in_storage(const reading& r, storage s, const call& c);

/// What an implementation answers where the reference is undefined.
enum class null_behaviour { undefined, not_finite, zero, value };

null_behaviour classify_null(const answer& a, int width);

}  // namespace mathc::proofs::conform
