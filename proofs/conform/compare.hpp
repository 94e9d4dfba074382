// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/conform/compare.hpp: whether an implementation's answer to a call agrees with the reference's. Doubles
// screen; a disagreement is only reported once the reference's exact value (symbolic/, at the rationals the
// inputs are) confirms it, decided by certified arithmetic (symbolic/certified.hpp).
#pragma once

#include "proofs/conform/operators.hpp"

namespace mathc::proofs::conform {

enum class mismatch {
  none,             ///< within the tolerance, or undefined where the reference is
  value,            ///< a component further from the exact value than the tolerance
  not_finite,       ///< an infinity or a NaN where the reference has a finite value
  undefined,        ///< "undefined here" where the reference has a value
  value_at_null,    ///< a finite value where the reference is undefined (the inverse of 0)
  skipped,          ///< the reference's value is outside the range of double: nothing to compare with
  undecided,        ///< no certified decision whether the error is within the tolerance (never a verdict)
};

struct comparison {
  mismatch what = mismatch::none;
  int component = -1;   ///< the first component off, for mismatch::value
  double error = 0;     ///< its distance from the exact value, in units of the tolerance's eps * scale
  answer reference;     ///< the reference's answer in doubles
};

/// How far off an answer may be: each component within ulps * 2^-52 * scale(c) of the exact value.
double tolerance(const call& c, double ulps);

/// `got` against the reference at `c`.
comparison compare(const call& c, const answer& got, double ulps);

/// True for the mismatches that fail conform.
inline bool fails(mismatch m) { return m != mismatch::none && m != mismatch::skipped; }

}  // namespace mathc::proofs::conform
