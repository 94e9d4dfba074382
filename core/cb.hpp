// SPDX-License-Identifier: GPL-2.0-or-later
// core/cb.hpp: the CB ("complex base") product U*V, numeric (double, Eigen). Not associative.
// Twin: symbolic/cb.hpp. Definition: docs/algebra.md, "U * V: the CB product".
#pragma once

#include "core/lang/mode.hpp"
#include "core/quat.hpp"

namespace mathc::num {

/// `U * V`, written out component by component:
///   [u0 v0 + u1 v1 + u2 v2 + u3 v3,   u1 v0 - u0 v1 + u3 v2 - u2 v3,
///    u2 v0 - u0 v2 + u1 v3 - u3 v1,   u0 v3 - u3 v0 - u2 v1 + u1 v2]
/// The page defines it by the transform `U*V = (x0*V)^(U*x0)`; the tests hold this form to it.
quat cb(const quat& u, const quat& v);

/// `A * B` of complex quaternions, by the mode's rule (core/complexify.hpp).
cquat cb(const cquat& a, const cquat& b, quat_mode mode);

}  // namespace mathc::num
