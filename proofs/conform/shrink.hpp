// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/conform/shrink.hpp: a disagreement made small. A candidate is kept only when the implementation still
// disagrees there by the exact check (compare.hpp), so the shrunk call is a counterexample, never a near one.
#pragma once

#include "proofs/conform/operators.hpp"

#include <functional>

namespace mathc::proofs::conform {

/// `failing` moved, one component at a time and while each move keeps `still_fails` true, toward simpler
/// values: 0, then small integers, then 1, 2 or 5 times a power of ten no larger than the component, then the
/// component rounded to fewer digits. At most `max_steps` calls of `still_fails`.
call shrink(const call& failing, const std::function<bool(const call&)>& still_fails, std::size_t max_steps = 2000);

/// How simple a double is, smaller simpler: 0, then fewer significant digits, then nearer 1 in magnitude.
double complexity(double x);

}  // namespace mathc::proofs::conform
