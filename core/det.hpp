// SPDX-License-Identifier: GPL-2.0-or-later
// core/det.hpp: the complex-quaternion "determinant" det(A) = Ai°^Ar + Ar°^Ai, numeric.
// Twin: symbolic/det.hpp. Definition: docs/algebra.md, "det(A): the complex-quaternion determinant".
#pragma once

#include "core/quat.hpp"

namespace mathc::num {

/// `det(A) = Ai° ^ Ar + Ar° ^ Ai`, a real quaternion, computed as the page defines it
/// (the suites show what it reduces to).
quat det(const cquat& a);

}  // namespace mathc::num
