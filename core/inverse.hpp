// SPDX-License-Identifier: GPL-2.0-or-later
// core/inverse.hpp: the quaternion inverse qinv (real, default mode, dual mode) and the CB inverse cinv.
// Twin: symbolic/inverse.hpp. Definition: docs/algebra.md, "qinv" and "cinv"; readings 2, 3 and 5 of docs/readings.md.
#pragma once

#include "core/lang/mode.hpp"
#include "core/quat.hpp"

namespace mathc::num {

/// `qinv(U) = U° / sumsq(U)`. A zero quaternion is a domain error ("not invertible").
quat qinv(const quat& u);

/// `qinv(A)` of a complex quaternion:
///   standard mode  qinv(det(A)) ^ (Ai° - i*Ar°), a domain error when det(A) = 0
///   dual mode      qinv(Ar) - i*(qinv(Ar) ^ Ai ^ qinv(Ar)), a domain error when Ar = 0
cquat qinv(const cquat& a, quat_mode mode);

/// `cinv(U) = [a b c -d] / sumsq(U)`, as the page's formula gives it (its prose says U / sumsq(U)).
quat cinv(const quat& u);

}  // namespace mathc::num
