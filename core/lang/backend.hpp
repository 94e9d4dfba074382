// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/backend.hpp: what the evaluator (core/lang/evaluate.hpp) needs of a backend, as a concept. Two models:
// core/numeric_backend.hpp (an element is one number per trial of a batch) and symbolic/symbolic_backend.hpp
// (one expression). Each operation may throw mathc::error; the evaluator adds the place.
#pragma once

#include "core/lang/ast.hpp"
#include "core/lang/builtin_member.hpp"
#include "core/lang/builtins.hpp"
#include "core/lang/mode.hpp"
#include "core/lang/value.hpp"

#include <array>
#include <complex>
#include <concepts>
#include <optional>
#include <utility>
#include <vector>

namespace mathc::lang {

namespace detail {

/// `b.F(x_1, ..., x_n, complex)` of n = sizeof...(I) elements gives an element.
template <class B, builtin F, std::size_t... I>
constexpr bool takes_elements(std::index_sequence<I...>) {
  return requires(const B& b, const typename B::element& x, bool complex) {
    { builtin_member<F>::call(b, (void(I), x)..., complex) } -> std::same_as<typename B::element>;
  };
}

/// `b.F(v_1, ..., v_n)` of n = sizeof...(I) values gives `Result`.
template <class B, builtin F, class Result, std::size_t... I>
constexpr bool takes_values(std::index_sequence<I...>) {
  return requires(const B& b, const typename B::value& v) {
    { builtin_member<F>::call(b, (void(I), v)...) } -> std::same_as<Result>;
  };
}

template <builtin F>
using arguments = std::make_index_sequence<static_cast<std::size_t>(info_of(F).arity)>;

}  // namespace detail

/// The members a backend has for the built-in F, one per mapping of its overloads (core/lang/builtins.inc), each
/// named after F and called by the evaluator once it has checked the arguments' shapes:
///   each                 b.F(x, complex) -> element, for every element x of the argument
///   scalars              b.F(x_1, ..., x_n, complex) -> element, for n 1x1 arguments
///   quaternion           b.F(q, complex, mode) -> quat4
///   square_to_scalar     b.F(m) -> element                    elements_to_scalar  b.F(v) -> element
///   square_to_square     b.F(m) -> std::vector<element>, the result's elements, column-major
///   vectors_to_scalar    b.F(v_1, ..., v_n) -> element
/// where `complex` is the arguments' kind (any of them complex) and `mode` the QuaternionMode in force.
template <class B, builtin F>
concept computes = (!takes(F, mapping::each) || detail::takes_elements<B, F>(std::make_index_sequence<1>{})) &&
                   (!takes(F, mapping::scalars) || detail::takes_elements<B, F>(detail::arguments<F>{})) &&
                   (!takes(F, mapping::quaternion) ||
                    requires(const B& b, const typename B::quat4& q, bool complex, quat_mode mode) {
                      { builtin_member<F>::call(b, q, complex, mode) } -> std::same_as<typename B::quat4>;
                    }) &&
                   (!takes(F, mapping::square_to_scalar) ||
                    detail::takes_values<B, F, typename B::element>(std::make_index_sequence<1>{})) &&
                   (!takes(F, mapping::square_to_square) ||
                    detail::takes_values<B, F, std::vector<typename B::element>>(std::make_index_sequence<1>{})) &&
                   (!takes(F, mapping::elements_to_scalar) ||
                    detail::takes_values<B, F, typename B::element>(std::make_index_sequence<1>{})) &&
                   (!takes(F, mapping::vectors_to_scalar) ||
                    detail::takes_values<B, F, typename B::element>(detail::arguments<F>{}));

/// Every built-in's members: a backend without one of them is not a backend, and does not compile.
template <class B>
concept computes_builtins = true
#define MATHC_BUILTIN(id, ...) &&computes<B, builtin::id>
#include "core/lang/builtins.inc"
#undef MATHC_BUILTIN
    ;

template <class B>
concept backend = requires(const B& b, const typename B::element& e, const typename B::quat4& q,
                           std::complex<double> c, const number& literal, bool complex, quat_mode mode) {
  requires std::same_as<typename B::value, basic_value<typename B::element>>;
  requires std::same_as<typename B::quat4, std::array<typename B::element, 4>>;
  // Constants: a number the tool made, from its double; a literal of the source, which an exact backend reads
  // from its digits (1.00000000000000000001 is not 1); the named ones exactly (the symbolic backend's pi is Pi).
  { b.constant(c) } -> std::same_as<typename B::element>;
  { b.literal(literal) } -> std::same_as<typename B::element>;
  { b.pi() } -> std::same_as<typename B::element>;
  /// The integer the element is, the same in every trial and exactly (an index, a mode), as a double; nullopt
  /// when it is not a constant. A constant that is not an integer, or not provably one, throws mathc::error
  /// saying which.
  { b.as_integer(e) } -> std::same_as<std::optional<double>>;
  // Scalars. `complex` is the kind: a real-kind power with no real value is an error.
  { b.add(e, e) } -> std::same_as<typename B::element>;
  { b.subtract(e, e) } -> std::same_as<typename B::element>;
  { b.multiply(e, e) } -> std::same_as<typename B::element>;
  { b.divide(e, e) } -> std::same_as<typename B::element>;
  { b.power(e, e, complex) } -> std::same_as<typename B::element>;
  { b.negate(e) } -> std::same_as<typename B::element>;
  // Quaternions, scalar first.
  { b.hamilton(q, q, complex, mode) } -> std::same_as<typename B::quat4>;
  { b.cb(q, q, complex, mode) } -> std::same_as<typename B::quat4>;
  { b.conj(q, complex) } -> std::same_as<typename B::quat4>;
  // The built-ins (core/lang/builtins.inc), a member each, after the evaluator has checked the arguments.
  requires computes_builtins<B>;
};

/// A backend that checks every value it makes (the numeric one in a session refuses overflow): the innermost node
/// then names the place.
template <class B>
concept checks_results = requires(const B& b, const typename B::value& v) { b.check_result(v); };

}  // namespace mathc::lang
