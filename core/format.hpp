// SPDX-License-Identifier: GPL-2.0-or-later
// core/format.hpp: numbers and quaternions printed as Math-c prints them: 6 significant digits (%g),
// complex as `-1.11575+3.11575i`, `3i`, quaternions as `[0.866025 -0.19625 0.28035 0.3645]`.
#pragma once

#include "core/quat.hpp"

#include <string>

namespace mathc::num {

/// Math-c's 6 significant digits; the REPL's `format long` shows 16, which tell any two doubles apart but a few.
inline constexpr int short_digits = 6;
inline constexpr int long_digits = 16;

/// `%g` with `digits` significant digits, no trailing zeros; -0 prints as 0.
std::string format_number(double x, int digits = short_digits);

/// `a+bi`, `a-bi`, `bi` when the real part is 0, `a` when the imaginary part is 0.
std::string format_number(complex z, int digits = short_digits);

/// `[a b c d]`, elements separated by one space.
std::string format_quat(const quat& q);
std::string format_quat(const cquat& q);

}  // namespace mathc::num
