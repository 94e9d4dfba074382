// SPDX-License-Identifier: GPL-2.0-or-later
#include "core/lang/builtins.hpp"

#include <array>

namespace mathc::lang {
namespace {

constexpr std::array<builtin_info, 16> builtins = {{
    {builtin::qinv, "qinv", 1},
    {builtin::cinv, "cinv", 1},
    {builtin::det, "det", 1},
    {builtin::unit_v, "unitV", 1},
    {builtin::sumsq, "sumsq", 1},
    {builtin::dot, "dot", 2},
    {builtin::heronf, "heronf", 3},
    {builtin::cconj, "cj", 1},
    {builtin::inv, "inv", 1},
    {builtin::sqrt, "sqrt", 1},
    {builtin::cos, "cos", 1},
    {builtin::sin, "sin", 1},
    {builtin::abs, "abs", 1},
    {builtin::real, "real", 1},
    {builtin::imag, "imag", 1},
    {builtin::quaternion_mode, "QuaternionMode", 1},
}};

}  // namespace

std::optional<builtin_info> find_builtin(std::string_view name) {
  for (const auto& b : builtins)
    if (b.name == name) return b;
  return std::nullopt;
}

std::optional<constant> find_constant(std::string_view name) {
  if (name == "pi") return constant::pi;
  if (name == "x0") return constant::x0;
  if (name == "i" || name == "j") return constant::imaginary_unit;
  return std::nullopt;
}

}  // namespace mathc::lang
