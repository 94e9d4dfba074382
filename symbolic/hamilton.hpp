// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/hamilton.hpp: the quaternion (Hamilton) product U^V and the two conjugates, over GiNaC expressions.
// Twin: core/hamilton.hpp. Definition: docs/algebra.md, "U ^ V: the quaternion (Hamilton) product".
#pragma once

#include "core/lang/mode.hpp"
#include "symbolic/quat.hpp"

namespace mathc::sym {

/// `U ^ V`, the Hamilton product with i^2 = j^2 = k^2 = ijk = -1:
///   [u0 v0 - u1 v1 - u2 v2 - u3 v3,   u0 v1 + u1 v0 + u2 v3 - u3 v2,
///    u0 v2 - u1 v3 + u2 v0 + u3 v1,   u0 v3 + u1 v2 - u2 v1 + u3 v0]
quat hamilton(const quat& u, const quat& v);

/// `A ^ B` of complex quaternions, by the mode's rule (symbolic/complexify.hpp).
cquat hamilton(const cquat& a, const cquat& b, quat_mode mode);

/// `U°` (also written `U'`): the quaternion conjugate `[a -b -c -d]`.
quat conj(const quat& u);

/// `A°` of a complex quaternion: `Ar° + i*Ai°`, conjugating the quaternion units but not i.
cquat conj(const cquat& a);

/// `cj(A)`: the complex conjugate of each element, `Ar - i*Ai`.
cquat cconj(const cquat& a);

}  // namespace mathc::sym
