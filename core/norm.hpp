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

/// `unitV(x)`: x scaled to magnitude 1. A zero argument is a domain_error.
double unit_v(double x);
complex unit_v(complex z);
quat unit_v(const quat& u);
cquat unit_v(const cquat& a);

/// `heronf(a, b, c)`: the area of the triangle with sides a, b, c, sqrt(p(p-a)(p-b)(p-c)) with p = (a+b+c)/2.
/// Sides that form no triangle (the radicand below zero beyond rounding) are a domain_error.
double heronf(double a, double b, double c);

}  // namespace mathc::num
