// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/quat.hpp: the symbolic quaternion types (four GiNaC expressions), the constant x0, the registry of
// the symbols U0..U3, Ar0..Ai3, zr, zi, and the conversions to and from the numeric types.
// Twin: core/quat.hpp. Definition: docs/algebra.md; symbol names: docs/suites.md, "Symbols".
#pragma once

#include "core/quat.hpp"

#include <ginac/ginac.h>

#include <array>
#include <string>
#include <string_view>

namespace mathc::sym {

/// A real quaternion `[a b c d]` = a + b i + c j + d k, **scalar first**, as Math-c writes it: q[0] is the scalar.
/// Each component is a real-valued expression.
using quat = std::array<GiNaC::ex, 4>;

/// A complex quaternion `A = Ar + i*Ai`, kept as its two real quaternions `re` = Ar and `im` = Ai.
struct cquat {
  quat re, im;
};

/// A complex scalar `z = re + i*im`, kept as its two real parts.
struct complex {
  GiNaC::ex re, im;
};

/// The constant `x0 = [1 0 0 0]`, the identity of `^`.
quat x0();

/// The real quaternion `[0 0 0 0]`.
quat zero();

/// The real symbol named `name`, the same object on every call: GiNaC compares symbols by identity, not by name,
/// so every layer (the evaluator, the prover, the tests) must take its symbols from here. Thread-safe.
GiNaC::realsymbol symbol(const std::string& name);

/// The quaternion of the symbols `name0 name1 name2 name3`: quat_symbols("U") is [U0 U1 U2 U3].
quat quat_symbols(std::string_view name);

/// The complex quaternion of the symbols `namer0..namer3` + i*`namei0..namei3`: for "A", Ar0..Ar3 and Ai0..Ai3.
cquat cquat_symbols(std::string_view name);

/// The complex scalar `namer + i*namei`: for "z", zr + i*zi.
complex complex_symbol(std::string_view name);

/// Component-wise u + v, u - v and the scalar multiple s*u (s a real expression).
quat add(const quat& u, const quat& v);
quat subtract(const quat& u, const quat& v);
quat scale(const GiNaC::ex& s, const quat& u);
cquat add(const cquat& a, const cquat& b);
cquat subtract(const cquat& a, const cquat& b);
cquat scale(const GiNaC::ex& s, const cquat& a);

/// A complex quaternion from its real and imaginary parts; `A = re + i*0` for a real quaternion.
cquat make_cquat(const quat& re, const quat& im);
cquat make_cquat(const quat& re);

/// The exact rational equal to the double `x` (every finite double is a dyadic rational m/2^k), so that a
/// substituted value is the very number the numeric backend saw, and rounding happens only in to_numeric.
/// !!! A NaN or an infinity has no rational value: a mathc::error.
GiNaC::ex from_numeric(double x);
complex from_numeric(num::complex z);
quat from_numeric(const num::quat& u);
cquat from_numeric(const num::cquat& a);

/// The value of an expression that evaluates to a real number: evalf() (at GiNaC::Digits), then to double.
/// Anything else (a free symbol, a non-real number, a value outside the double range) is a mathc::error naming
/// the expression; never a NaN.
double to_numeric(const GiNaC::ex& x);
num::complex to_numeric(const complex& z);
num::quat to_numeric(const quat& u);
num::cquat to_numeric(const cquat& a);

/// Adds to `m` the substitution of the value of the variable `name` for its symbols, exactly (from_numeric):
/// a real binds `name`, a complex `namer` and `namei`, a quat `name0..name3`, a cquat `namer0..namei3`.
void bind(GiNaC::exmap& m, std::string_view name, double x);
void bind(GiNaC::exmap& m, std::string_view name, num::complex z);
void bind(GiNaC::exmap& m, std::string_view name, const num::quat& u);
void bind(GiNaC::exmap& m, std::string_view name, const num::cquat& a);

/// Each component with the substitution `m` applied (GiNaC::ex::subs).
GiNaC::ex subs(const GiNaC::ex& x, const GiNaC::exmap& m);
complex subs(const complex& z, const GiNaC::exmap& m);
quat subs(const quat& u, const GiNaC::exmap& m);
cquat subs(const cquat& a, const GiNaC::exmap& m);

}  // namespace mathc::sym
