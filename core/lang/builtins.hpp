// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/builtins.hpp: the one table of Math-c's built-in functions: each one's name, the shapes it takes
// and gives, the kind of its result, how its degree grows and its help line. The evaluator checks a call against
// its entry and hands the elements to the backend's function(), quaternion_function() or matrix_function()
// (core/lang/backend.hpp). Adding a built-in: an entry here, and its case in each backend (core/numeric_backend.cpp
// and symbolic/symbolic_backend.cpp).
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace mathc::lang {

enum class builtin {
  qinv, cinv, det, unit_v, sumsq, dot, heronf, cconj,  // the page's quaternion functions
  inv, sqrt, cos, sin, abs, real, imag,                // Octave's, as the page uses them
  quaternion_mode,                                     // QuaternionMode(a): a statement, it has no value
};

/// What a built-in takes and gives, and so which backend entry computes it.
enum class mapping {
  each,               ///< any value, element by element, to one of its shape: backend function()
  scalars,            ///< 1x1 arguments to a 1x1: backend function()
  quaternion,         ///< a 1x4 or 4x1 to a quaternion of its orientation: backend quaternion_function()
  square_to_scalar,   ///< a square matrix to a 1x1: backend matrix_function()
  square_to_square,   ///< a square matrix to one of its size: backend matrix_function()
  elements_to_scalar, ///< all the elements of any value to a 1x1: backend matrix_function()
  vectors_to_scalar,  ///< vectors of one length to a 1x1: backend matrix_function()
  statement,          ///< QuaternionMode: not a function at all
};

/// The degree of a result in the components of the arguments (for the Schwartz-Zippel bound, proofs/degree.hpp):
/// each element of the result is P/Q with P of degree `numerator` and one Q, real, of degree `denominator` for
/// all of them. A built-in that is not rational in its arguments (a root, a cosine) has none.
struct degree_rule {
  std::size_t numerator = 0, denominator = 0;
};

/// One way a built-in may be called.
struct overload {
  lang::mapping mapping;
  bool real_result = false;                       ///< the result is of real kind whatever the arguments' kind
  std::optional<degree_rule> degree;              ///< for real arguments
  std::optional<degree_rule> complex_degree = {}; ///< for complex ones, if it differs
};

struct builtin_info {
  builtin id;
  std::string_view name;  ///< the Math-c spelling: `unitV`, `cj`, `QuaternionMode`
  int arity;
  std::span<const overload> overloads;  ///< tried in order: the first whose mapping fits the arguments
  bool real_arguments;                  ///< a complex argument is an error (cinv, heronf)
  std::string_view summary;             ///< one line for help
};

/// The function `name` names, if any.
std::optional<builtin_info> find_builtin(std::string_view name);

/// The table's entry of `f`.
const builtin_info& info_of(builtin f);

/// Every built-in, in the table's order.
std::span<const builtin_info> all_builtins();

/// "a quaternion (1x4 or 4x1) or a square matrix": the shapes `f` takes, for an error message.
std::string expected_shapes(const builtin_info& f);

/// For a name that Octave knows and Math-c does not (`conj`, `norm`, `disp`, `exp`, `end`), what Math-c offers
/// instead, as a parenthesised hint to end an "undefined" message; empty for any other name.
std::string octave_hint(std::string_view name);

/// The constants the language predefines, unless a variable of the same name hides them.
enum class constant { pi, x0, imaginary_unit };
std::optional<constant> find_constant(std::string_view name);

}  // namespace mathc::lang
