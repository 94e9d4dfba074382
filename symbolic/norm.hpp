// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/norm.hpp: sumsq, dot, unitV and heronf over GiNaC expressions, with Octave's semantics.
// Twin: core/norm.hpp. Definition: docs/algebra.md, "unitV, sumsq, dot, heronf".
#pragma once

#include "symbolic/quat.hpp"

namespace mathc::sym {

/// `sumsq(U)`: the sum of the squared magnitudes of the elements, u0^2 + u1^2 + u2^2 + u3^2 (the components are
/// real); for a complex quaternion sum |a_k|^2 = sum (Ar_k^2 + Ai_k^2).
GiNaC::ex sumsq(const quat& u);
GiNaC::ex sumsq(const cquat& a);

/// `dot(U, V)`: sum conj(u_k) v_k; Octave conjugates the first argument, so for complex quaternions
///   dot(A, B) = sum (Ar_k Br_k + Ai_k Bi_k) + i * sum (Ar_k Bi_k - Ai_k Br_k).
GiNaC::ex dot(const quat& u, const quat& v);
complex dot(const cquat& a, const cquat& b);

/// `unitV(x)`: x scaled to magnitude 1, x / |x|: for a real x / abs(x), for a complex z / sqrt(zr^2 + zi^2), for a
/// quaternion x / sqrt(sumsq(x)).
/// !!! An argument that is identically zero (its magnitude normal()s to 0) is a domain error.
GiNaC::ex unit_v(const GiNaC::ex& x);
complex unit_v(const complex& z);
quat unit_v(const quat& u);
cquat unit_v(const cquat& a);

/// `heronf(a, b, c)`: the area of the triangle with sides a, b, c, sqrt(p(p-a)(p-b)(p-c)) with p = (a+b+c)/2.
/// !!! Sides whose radicand is a number below zero form no triangle: a domain error. A symbolic radicand
/// is not decided; it stays under the square root.
GiNaC::ex heronf(const GiNaC::ex& a, const GiNaC::ex& b, const GiNaC::ex& c);

}  // namespace mathc::sym
