// SPDX-License-Identifier: GPL-2.0-or-later
// core/cb.hpp: the CB ("complex base") product U*V, numeric (double, Eigen). Not associative.
// Twin: symbolic/cb.hpp. Definition: docs/algebra.md, "U * V: the CB product".
#pragma once

#include "core/lang/mode.hpp"
#include "core/quat.hpp"

#include <array>

namespace mathc::num {

/// The components of `U * V`, written out:
///   [u0 v0 + u1 v1 + u2 v2 + u3 v3,   u1 v0 - u0 v1 + u3 v2 - u2 v3,
///    u2 v0 - u0 v2 + u1 v3 - u3 v1,   u0 v3 - u3 v0 - u2 v1 + u1 v2]
/// as `Scalar`s, for any `Q` of four entries that multiply and add (a `quat`, or four columns of real lanes).
/// The page defines it by the transform `U*V = (x0*V)^(U*x0)`; the tests hold this form to it.
template <class Scalar, class Q>
std::array<Scalar, 4> cb_components(const Q& u, const Q& v) {
  return {u[0] * v[0] + u[1] * v[1] + u[2] * v[2] + u[3] * v[3], u[1] * v[0] - u[0] * v[1] + u[3] * v[2] - u[2] * v[3],
          u[2] * v[0] - u[0] * v[2] + u[1] * v[3] - u[3] * v[1], u[0] * v[3] - u[3] * v[0] - u[2] * v[1] + u[1] * v[2]};
}

/// `U * V`, the CB product.
quat cb(const quat& u, const quat& v);

/// `A * B` of complex quaternions, by the mode's rule (core/complexify.hpp).
cquat cb(const cquat& a, const cquat& b, quat_mode mode);

}  // namespace mathc::num
