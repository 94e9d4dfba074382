// SPDX-License-Identifier: GPL-2.0-or-later
#include "core/lang/builtins.hpp"

#include <array>

namespace mathc::lang {
namespace {

using m = mapping;

// The degrees (docs/verdicts.md, "Exact random points"): qinv(U) = U°/sumsq(U); a complex quaternion's is
// qinv(det(A))^(Ai° - i*Ar°) (default) or qinv(Ar) - i*(qinv(Ar)^Ai^qinv(Ar)) (dual), both of degree 3 over the
// real |det(A)|^2 or |Ar|^4 of degree 4; det(A) = Ai°^Ar + Ar°^Ai is bilinear.
constexpr degree_rule same{1, 0}, bilinear{2, 0}, inverse{1, 2}, complex_inverse{3, 4};

constexpr overload qinv_forms[] = {{m::quaternion, false, inverse, complex_inverse}};
constexpr overload cinv_forms[] = {{m::quaternion, false, inverse}};
constexpr overload det_forms[] = {{m::quaternion, true, bilinear}, {m::square_to_scalar, false, std::nullopt}};
constexpr overload unit_v_forms[] = {{m::scalars, false, std::nullopt}, {m::quaternion, false, std::nullopt}};
constexpr overload sumsq_forms[] = {{m::elements_to_scalar, true, bilinear}};
constexpr overload dot_forms[] = {{m::vectors_to_scalar, false, bilinear}};
constexpr overload heronf_forms[] = {{m::scalars, true, std::nullopt}};
constexpr overload same_forms[] = {{m::each, false, same}};
constexpr overload inv_forms[] = {{m::square_to_square, false, std::nullopt}};
constexpr overload root_forms[] = {{m::each, false, std::nullopt}};
constexpr overload abs_forms[] = {{m::each, true, std::nullopt}};
constexpr overload part_forms[] = {{m::each, true, same}};
constexpr overload statement_forms[] = {{m::statement, false, std::nullopt}};

constexpr std::array<builtin_info, 16> builtins = {{
    {builtin::qinv, "qinv", 1, qinv_forms, false, "the inverse of a quaternion: U°/sumsq(U); of a complex one, by the mode"},
    {builtin::cinv, "cinv", 1, cinv_forms, true, "the inverse for the CB product of a real quaternion"},
    {builtin::det, "det", 1, det_forms, false, "a complex quaternion's determinant Ai°^Ar + Ar°^Ai; a square matrix's"},
    {builtin::unit_v, "unitV", 1, unit_v_forms, false, "the unit vector: a quaternion over its norm; a scalar's sign"},
    {builtin::sumsq, "sumsq", 1, sumsq_forms, false, "the sum of the squared magnitudes of the elements"},
    {builtin::dot, "dot", 2, dot_forms, false, "the dot product of two vectors of one length, the left one conjugated"},
    {builtin::heronf, "heronf", 3, heronf_forms, true, "Heron's formula: the area of a triangle of sides a, b, c"},
    {builtin::cconj, "cj", 1, same_forms, false, "the complex conjugate of each element"},
    {builtin::inv, "inv", 1, inv_forms, false, "the inverse of a square matrix"},
    {builtin::sqrt, "sqrt", 1, root_forms, false, "the square root of each element (a negative real one is an error)"},
    {builtin::cos, "cos", 1, root_forms, false, "the cosine of each element"},
    {builtin::sin, "sin", 1, root_forms, false, "the sine of each element"},
    {builtin::abs, "abs", 1, abs_forms, false, "the magnitude of each element"},
    {builtin::real, "real", 1, part_forms, false, "the real part of each element"},
    {builtin::imag, "imag", 1, part_forms, false, "the imaginary part of each element"},
    {builtin::quaternion_mode, "QuaternionMode", 1, statement_forms, false,
     "QuaternionMode(0) or (1): the default or the dual meaning of complex quaternions from here on"},
}};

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

const builtin_info& info_of(builtin f) {
  for (const auto& b : builtins)
    if (b.id == f) return b;
  return builtins.back();  // unreachable: every builtin has its entry
}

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
