// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/cb.hpp: the CB ("complex base") product U*V over GiNaC expressions. Not associative.
// Twin: core/cb.hpp. Definition: docs/algebra.md, "U * V: the CB product".
#pragma once

#include "core/lang/mode.hpp"
#include "symbolic/quat.hpp"

namespace mathc::sym {

/// `U * V` by the transform that defines it on the page, `U*V = (x0*V)^(U*x0)`: the Hamilton product of
/// x0*V = [v0 -v1 -v2 v3] and U*x0 = [u0 u1 u2 -u3]. Its twin core/cb.hpp writes the product out component by
/// component instead, and tests/symbolic/differential_test.cpp holds the two together.
quat cb(const quat& u, const quat& v);

/// `A * B` of complex quaternions, by the mode's rule (symbolic/complexify.hpp).
cquat cb(const cquat& a, const cquat& b, quat_mode mode);

}  // namespace mathc::sym
