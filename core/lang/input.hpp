// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/input.hpp: the kinds of a declared input variable (a suite's `vars U V : quat`), shared by both
// backends: how many components a variable has, and whether they are complex.
// Symbol names: docs/suites.md, "Symbols".
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace mathc::lang {

/// What a declared variable holds. Its value is a 1x1 (real, complex) or a 1x4 (quat, cquat) of that kind.
enum class input_kind {
  real,     ///< k: the symbol k
  complex,  ///< z: zr + i*zi
  quat,     ///< U: [U0 U1 U2 U3]
  cquat,    ///< A: [Ar0+i*Ai0 ... Ar3+i*Ai3]
};

/// The kind a suite spells `real`, `complex`, `quat` or `cquat`; nullopt for any other word.
inline std::optional<input_kind> parse_input_kind(std::string_view word) {
  if (word == "real") return input_kind::real;
  if (word == "complex") return input_kind::complex;
  if (word == "quat") return input_kind::quat;
  if (word == "cquat") return input_kind::cquat;
  return std::nullopt;
}

/// "real", "complex", "quat" or "cquat", as parse_input_kind reads it.
inline const char* to_string(input_kind k) {
  switch (k) {
    case input_kind::real: return "real";
    case input_kind::complex: return "complex";
    case input_kind::quat: return "quat";
    case input_kind::cquat: return "cquat";
  }
  return "?";
}

/// 1 for a scalar kind, 4 for a quaternion kind: the elements of the variable's value.
inline std::size_t components(input_kind k) { return k == input_kind::quat || k == input_kind::cquat ? 4 : 1; }

/// True for complex and cquat: the value's static kind flag (basic_value::complex).
inline bool is_complex(input_kind k) { return k == input_kind::complex || k == input_kind::cquat; }

}  // namespace mathc::lang
