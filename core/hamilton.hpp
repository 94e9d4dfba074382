// SPDX-License-Identifier: GPL-2.0-or-later
// core/hamilton.hpp: the quaternion (Hamilton) product U^V and the two conjugates, numeric (double, Eigen).
// Twin: symbolic/hamilton.hpp. Definition: docs/algebra.md, "U ^ V: the quaternion (Hamilton) product".
#pragma once

#include "core/lang/mode.hpp"
#include "core/quat.hpp"

namespace mathc::num {

/// `U ^ V`, the Hamilton product with i^2 = j^2 = k^2 = ijk = -1.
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
