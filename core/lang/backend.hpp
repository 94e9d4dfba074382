// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/backend.hpp: what the evaluator (core/lang/evaluate.hpp) needs of a backend, as a concept. Two models:
// core/numeric_backend.hpp (an element is one number per trial of a batch) and symbolic/symbolic_backend.hpp
// (one expression). Each operation may throw mathc::error; the evaluator adds the place.
#pragma once

#include "core/lang/builtins.hpp"
#include "core/lang/mode.hpp"
#include "core/lang/value.hpp"

#include <array>
#include <complex>
#include <concepts>
#include <optional>
#include <span>
#include <vector>

namespace mathc::lang {

template <class B>
concept backend = requires(const B& b, const typename B::element& e, const typename B::quat4& q,
                           std::complex<double> c, bool complex, quat_mode mode, builtin f,
                           std::span<const typename B::element> elements,
                           const std::vector<typename B::value>& values) {
  requires std::same_as<typename B::value, basic_value<typename B::element>>;
  requires std::same_as<typename B::quat4, std::array<typename B::element, 4>>;
  // Constants: a literal's double, and the named ones exactly (the symbolic backend's pi is Pi).
  { b.constant(c) } -> std::same_as<typename B::element>;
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
  // The built-ins (core/lang/builtins.hpp), after the evaluator has checked the arguments against the table:
  // function() for the mappings `each` (one element) and `scalars`, quaternion_function() for `quaternion`, and
  // matrix_function() for the others, which returns the result's elements.
  { b.function(f, elements, complex) } -> std::same_as<typename B::element>;
  { b.quaternion_function(f, q, complex, mode) } -> std::same_as<typename B::quat4>;
  { b.matrix_function(f, values) } -> std::same_as<std::vector<typename B::element>>;
};

/// A backend that checks every value it makes (the numeric one in a session refuses overflow): the innermost node
/// then names the place.
template <class B>
concept checks_results = requires(const B& b, const typename B::value& v) { b.check_result(v); };

}  // namespace mathc::lang
