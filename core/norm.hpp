// SPDX-License-Identifier: GPL-2.0-or-later
// core/norm.hpp: sumsq, dot, unitV and heronf, numeric (double, Eigen), with Octave's semantics.
// Twin: symbolic/norm.hpp. Definition: docs/algebra.md, "unitV, sumsq, dot, heronf".
#pragma once

#include "core/quat.hpp"

namespace mathc::num {

/// `sumsq(U)`: the sum of the squared magnitudes of the elements, |u0|^2 + ... + |u3|^2.
double sumsq(const quat& u);
double sumsq(const cquat& a);

/// `dot(U, V)`: sum conj(u_k) v_k; Octave conjugates the first argument.
double dot(const quat& u, const quat& v);
complex dot(const cquat& a, const cquat& b);

/// The power of two nearest above the largest magnitude of `u`'s elements, 0 for 0. Dividing by it is exact and
/// brings the elements into [0.5, 1], so a norm or an inverse computed after it neither overflows nor underflows
/// anywhere in the range of double (`qinv([1e155 0 0 0])`, `qinv([1e-200 0 0 0])`).
double binary_scale(const quat& u);
double binary_scale(const cquat& a);

/// `unitV(x)`: x scaled to magnitude 1. A zero argument is a domain error.
double unit_v(double x);
complex unit_v(complex z);
quat unit_v(const quat& u);
cquat unit_v(const cquat& a);

/// `heronf(a, b, c)`: the area of the triangle with sides a, b, c, sqrt(p(p-a)(p-b)(p-c)) with p = (a+b+c)/2.
/// Sides that form no triangle (the radicand below zero beyond rounding) are a domain error.
double heronf(double a, double b, double c);

}  // namespace mathc::num
