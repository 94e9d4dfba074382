// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/builtins.inc: Math-c's built-in functions, one line each, as SymEngine's type_codes.inc lists its
// types. Not a header: a file that includes it first defines
//
//   MATHC_BUILTIN(id, spelling, arity, real_arguments, summary, overloads...)
//
// and so makes, from these lines, the enumeration lang::builtin and the table (core/lang/builtins.hpp), the
// members a backend must have (core/lang/backend.hpp) and the switch from an id to its member
// (core/lang/builtin_member.hpp). `id` is the C++ name and the backends' member; `spelling` the Math-c name;
// `real_arguments` makes a complex argument an error; each overload is {mapping, real_result, degree[,
// complex_degree]} (lang::overload), tried in order. The order of the lines is the order of `help`.
//
// No include guard: it is read once per use.

MATHC_BUILTIN(qinv, "qinv", 1, false, "the inverse of a quaternion: U°/sumsq(U); of a complex one, by the mode",
              {quaternion, false, inverse, complex_inverse})
MATHC_BUILTIN(cinv, "cinv", 1, true, "the inverse for the CB product of a real quaternion",
              {quaternion, false, inverse})
MATHC_BUILTIN(det, "det", 1, false, "a complex quaternion's determinant Ai°^Ar + Ar°^Ai; a square matrix's",
              {quaternion, true, bilinear}, {square_to_scalar, false, none})
MATHC_BUILTIN(unit_v, "unitV", 1, false, "the unit vector: a quaternion over its norm; a scalar's sign",
              {scalars, false, none}, {quaternion, false, none})
MATHC_BUILTIN(sumsq, "sumsq", 1, false, "the sum of the squared magnitudes of the elements",
              {elements_to_scalar, true, bilinear})
MATHC_BUILTIN(dot, "dot", 2, false, "the dot product of two vectors of one length, the left one conjugated",
              {vectors_to_scalar, false, bilinear})
MATHC_BUILTIN(heronf, "heronf", 3, true, "Heron's formula: the area of a triangle of sides a, b, c",
              {scalars, true, none})
MATHC_BUILTIN(cconj, "cj", 1, false, "the complex conjugate of each element", {each, false, same})
MATHC_BUILTIN(inv, "inv", 1, false, "the inverse of a square matrix", {square_to_square, false, none})
MATHC_BUILTIN(sqrt, "sqrt", 1, false, "the square root of each element (a negative real one is an error)",
              {each, false, none})
MATHC_BUILTIN(cos, "cos", 1, false, "the cosine of each element", {each, false, none})
MATHC_BUILTIN(sin, "sin", 1, false, "the sine of each element", {each, false, none})
MATHC_BUILTIN(abs, "abs", 1, false, "the magnitude of each element", {each, true, none})
MATHC_BUILTIN(real, "real", 1, false, "the real part of each element", {each, true, same})
MATHC_BUILTIN(imag, "imag", 1, false, "the imaginary part of each element", {each, true, same})
MATHC_BUILTIN(quaternion_mode, "QuaternionMode", 1, false,
              "QuaternionMode(0) or (1): the default or the dual meaning of complex quaternions from here on",
              {statement, false, none})
