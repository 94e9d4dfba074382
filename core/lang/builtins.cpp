// SPDX-License-Identifier: GPL-2.0-or-later
#include "core/lang/builtins.hpp"

#include <iterator>

namespace mathc::lang {
namespace {

using m = mapping;

/// The table, in core/lang/builtins.inc's order.
constexpr std::span<const builtin_info> builtins = detail::table;

// info_of() indexes the table by the enumeration, which holds as both are made from the same lines.
static_assert([] {
  for (std::size_t k = 0; k < std::size(detail::table); ++k)
    if (detail::table[k].id != static_cast<builtin>(k)) return false;
  return true;
}());

std::string_view shapes_of(mapping k) {
  switch (k) {
    case m::each: return "any value";
    case m::scalars: return "a scalar";
    case m::quaternion: return "a quaternion (1x4 or 4x1)";
    case m::square_to_scalar:
    case m::square_to_square: return "a square matrix";
    case m::elements_to_scalar: return "any value";
    case m::vectors_to_scalar: return "two vectors of one length";
    case m::statement: return "0 or 1";
  }
  return "";
}

}  // namespace

std::optional<builtin_info> find_builtin(std::string_view name) {
  for (const auto& b : builtins)
    if (b.name == name) return b;
  return std::nullopt;
}

std::span<const builtin_info> all_builtins() { return builtins; }

std::string expected_shapes(const builtin_info& f) {
  std::string out;
  if (f.real_arguments) out = f.arity == 1 ? "a real " : std::to_string(f.arity) + " real ";
  for (std::size_t k = 0; k < f.overloads.size(); ++k) {
    if (k > 0) out += " or ";
    std::string_view shape = shapes_of(f.overloads[k].mapping);
    if (f.real_arguments && shape.starts_with("a ")) shape.remove_prefix(2);
    out += shape;
    if (f.real_arguments && f.arity > 1 && f.overloads[k].mapping == m::scalars) out += "s";
  }
  return out;
}

std::string octave_hint(std::string_view name) {
  struct hint {
    std::string_view octave, instead;
  };
  static constexpr hint hints[] = {
      {"conj", "Math-c's complex conjugate is cj(x)"},
      {"norm", "a quaternion's norm is sqrt(sumsq(U))"},
      {"disp", "a statement without ';' prints its value"},
      {"end", "Math-c has no 'end' index: a quaternion's last element is U(3)"},
  };
  for (const auto& h : hints)
    if (h.octave == name) return " (" + std::string(h.instead) + ")";
  static constexpr std::string_view octave_functions[] = {"exp", "log", "tan", "acos", "asin", "atan", "atan2",
                                                            "cosh", "sinh", "floor", "round", "mod", "zeros", "ones"};
  for (auto f : octave_functions)
    if (f == name) {
      std::string list;
      for (const auto& b : builtins)
        if (b.overloads[0].mapping != m::statement) list += (list.empty() ? "" : ", ") + std::string(b.name);
      return " ('" + std::string(name) + "' is Octave's; Math-c's built-ins are " + list + ")";
    }
  return "";
}

std::optional<constant> find_constant(std::string_view name) {
  if (name == "pi") return constant::pi;
  if (name == "x0") return constant::x0;
  if (name == "i" || name == "j") return constant::imaginary_unit;
  return std::nullopt;
}

}  // namespace mathc::lang
