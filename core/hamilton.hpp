// SPDX-License-Identifier: GPL-2.0-or-later
// core/hamilton.hpp: the quaternion (Hamilton) product U^V and the two conjugates, numeric (double, Eigen).
// Twin: symbolic/hamilton.hpp. Definition: docs/algebra.md, "U ^ V: the quaternion (Hamilton) product".
#pragma once

#include "core/lang/mode.hpp"
#include "core/quat.hpp"

#include <array>

namespace mathc::num {

/// The components of `U ^ V`, the Hamilton product with i^2 = j^2 = k^2 = ijk = -1, as `Scalar`s, for any `Q` of
/// four entries that multiply and add: a `quat`, or four columns of real lanes in the numeric backend.
template <class Scalar, class Q>
std::array<Scalar, 4> hamilton_components(const Q& u, const Q& v) {
  return {u[0] * v[0] - u[1] * v[1] - u[2] * v[2] - u[3] * v[3], u[0] * v[1] + u[1] * v[0] + u[2] * v[3] - u[3] * v[2],
          u[0] * v[2] - u[1] * v[3] + u[2] * v[0] + u[3] * v[1], u[0] * v[3] + u[1] * v[2] - u[2] * v[1] + u[3] * v[0]};
}

/// The components of `U°`, `[a -b -c -d]`, for any `Q` as hamilton_components takes.
template <class Scalar, class Q>
std::array<Scalar, 4> conj_components(const Q& u) {
  return {u[0], -u[1], -u[2], -u[3]};
}

/// `U ^ V`, the Hamilton product.
quat hamilton(const quat& u, const quat& v);

/// `A ^ B` of complex quaternions, by the mode's rule (core/complexify.hpp).
cquat hamilton(const cquat& a, const cquat& b, quat_mode mode);

/// `U°` (also written `U'`): the quaternion conjugate `[a -b -c -d]`.
quat conj(const quat& u);

/// `A°` of a complex quaternion: `Ar° + i*Ai°`, conjugating the quaternion units but not i.
cquat conj(const cquat& a);

/// `cj(A)`: the complex conjugate of each element, `Ar - i*Ai`.
cquat cconj(const cquat& a);

}  // namespace mathc::num
