// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/mode.hpp: the complex-quaternion mode, QuaternionMode(0) or QuaternionMode(1).
// Shared by both backends. The mode is a value passed to each operation, never global state:
// Math-c scopes it to the current environment, so each scope holds its own.
#pragma once

#include <optional>
#include <string_view>

namespace mathc {

/// How the imaginary unit of a complex quaternion `A = Ar + i*Ai` behaves in products of 4-vectors.
enum class quat_mode {
  standard,  ///< QuaternionMode(0), the default: i*i = -1, a complexified quaternion.
  dual,      ///< QuaternionMode(1): i*i = 0 in `^` and `*`, a dual quaternion.
};

/// The mode that `QuaternionMode(a)` selects: 0 is standard, 1 is dual; anything else is a mathc::error.
quat_mode quaternion_mode(double a);

/// "default" or "dual", as suites and reports spell it.
const char* to_string(quat_mode m);

/// The mode spelled "default" or "dual" (suites, `--mode`); nullopt for anything else.
std::optional<quat_mode> parse_mode(std::string_view name);

}  // namespace mathc
