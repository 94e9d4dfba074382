// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/builtins.hpp: the one table that maps Math-c's function and constant names to operations.
#pragma once

#include <optional>
#include <string_view>

namespace mathc::lang {

enum class builtin {
  qinv, cinv, det, unit_v, sumsq, dot, heronf, cconj,  // the page's quaternion functions
  inv, sqrt, cos, sin, abs, real, imag,                // Octave's, as the page uses them
  quaternion_mode,                                     // QuaternionMode(a): a statement, it has no value
};

struct builtin_info {
  builtin id;
  std::string_view name;  ///< the Math-c spelling: `unitV`, `cj`, `QuaternionMode`
  int arity;
};

/// The function `name` names, if any.
std::optional<builtin_info> find_builtin(std::string_view name);

/// The constants the language predefines, unless a variable of the same name hides them.
enum class constant { pi, x0, imaginary_unit };
std::optional<constant> find_constant(std::string_view name);

}  // namespace mathc::lang
