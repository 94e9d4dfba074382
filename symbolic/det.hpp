// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/det.hpp: the complex-quaternion "determinant" det(A) = Ai°^Ar + Ar°^Ai over GiNaC expressions.
// Twin: core/det.hpp. Definition: docs/algebra.md, "det(A): the complex-quaternion determinant".
#pragma once

#include "symbolic/quat.hpp"

namespace mathc::sym {

/// `det(A) = Ai° ^ Ar + Ar° ^ Ai`, a real quaternion, built as the page defines it (the suites show what it
/// reduces to: [2 dot(Ar,Ai) 0 0 0]).
quat det(const cquat& a);

}  // namespace mathc::sym
