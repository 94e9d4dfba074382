// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/inverse.hpp: the quaternion inverse qinv (real, default mode, dual mode) and the CB inverse cinv, over
// GiNaC expressions.
// Twin: core/inverse.hpp. Definition: docs/algebra.md, "qinv" and "cinv"; readings 2, 3 and 5 of docs/readings.md.
#pragma once

#include "core/lang/mode.hpp"
#include "symbolic/quat.hpp"

namespace mathc::sym {

/// `qinv(U) = U° / sumsq(U)`.
/// !!! A quaternion whose sumsq normal()s to 0 is a domain error ("not invertible (sumsq is 0)").
quat qinv(const quat& u);

/// `qinv(A)` of a complex quaternion:
///   standard mode  qinv(det(A)) ^ (Ai° - i*Ar°), with det(A) = Ai°^Ar + Ar°^Ai   (reading 2)
///   dual mode      qinv(Ar) - i*(qinv(Ar) ^ Ai ^ qinv(Ar))                      (reading 3)
/// The standard form is a left inverse only where sumsq(Ar) = sumsq(Ai): qinv(A)^A = x0 + i*(sumsq(Ai) -
/// sumsq(Ar))/det(A)(0).
/// !!! A domain error when det(A) (standard) or Ar (dual) normal()s to 0.
cquat qinv(const cquat& a, quat_mode mode);

/// `cinv(U) = [a b c -d] / sumsq(U)`, as the page's formula gives it (its prose says U / sumsq(U)).
/// !!! A quaternion whose sumsq normal()s to 0 is a domain error.
quat cinv(const quat& u);

}  // namespace mathc::sym
