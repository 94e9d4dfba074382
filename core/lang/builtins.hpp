// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/builtins.hpp: the one table of Math-c's built-in functions: each one's name, the shapes it takes
// and gives, the kind of its result, how its degree grows and its help line. The enumeration and the table are
// made from the list core/lang/builtins.inc. The evaluator checks a call against its entry and calls the
// backend's member of the built-in's name (core/lang/backend.hpp), which lang::backend requires of every backend.
//
// Adding a built-in: a line in core/lang/builtins.inc, and its member (declaration and definition) in each
// backend: core/numeric_backend.hpp/.cpp and symbolic/symbolic_backend.hpp/.cpp, with the arguments its
// mappings give (core/lang/backend.hpp). A backend without it does not compile.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace mathc::lang {

/// The built-ins, in the order of core/lang/builtins.inc: the page's quaternion functions, then Octave's as the
/// page uses them, then QuaternionMode(a), a statement that has no value.
enum class builtin {
#define MATHC_BUILTIN(id, ...) id,
#include "core/lang/builtins.inc"
#undef MATHC_BUILTIN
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

/// The degree of a result in the components of the arguments (for the Schwartz-Zippel bound, proofs/prove/degree.hpp):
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

namespace detail {

/// The names the overloads in core/lang/builtins.inc are written with.
namespace forms {
using enum lang::mapping;
// The degrees (docs/verdicts.md, "Exact random points"): qinv(U) = U°/sumsq(U); a complex quaternion's is
// qinv(det(A))^(Ai° - i*Ar°) (default) or qinv(Ar) - i*(qinv(Ar)^Ai^qinv(Ar)) (dual), both of degree 3 over the
// real |det(A)|^2 or |Ar|^4 of degree 4; det(A) = Ai°^Ar + Ar°^Ai is bilinear.
inline constexpr degree_rule same{1, 0}, bilinear{2, 0}, inverse{1, 2}, complex_inverse{3, 4};
inline constexpr std::optional<degree_rule> none;  ///< not rational in its arguments

#define MATHC_BUILTIN(id, spelling, arity, real_arguments, summary, ...) \
  inline constexpr overload id##_forms[] = {__VA_ARGS__};
#include "core/lang/builtins.inc"
#undef MATHC_BUILTIN
}  // namespace forms

/// Indexed by lang::builtin: the enumeration and the table come from the same lines.
inline constexpr builtin_info table[] = {
#define MATHC_BUILTIN(id, spelling, arity, real_arguments, summary, ...) \
  {builtin::id, spelling, arity, forms::id##_forms, real_arguments, summary},
#include "core/lang/builtins.inc"
#undef MATHC_BUILTIN
};

}  // namespace detail

/// The function `name` names, if any.
std::optional<builtin_info> find_builtin(std::string_view name);

/// The table's entry of `f`.
constexpr const builtin_info& info_of(builtin f) { return detail::table[static_cast<std::size_t>(f)]; }

/// Whether `f` has an overload of mapping `m`: which members of a backend it needs.
constexpr bool takes(builtin f, mapping m) {
  for (const overload& o : info_of(f).overloads)
    if (o.mapping == m) return true;
  return false;
}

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
