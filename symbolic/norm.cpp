// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/norm.cpp: the norms as sums of squares, the unit vector as a quotient by a GiNaC sqrt.
// Twin: core/norm.cpp.
#include "symbolic/norm.hpp"

#include "core/lang/error.hpp"
#include "symbolic/format.hpp"
#include "symbolic/residual.hpp"

namespace mathc::sym {

namespace {

[[noreturn]] void throw_no_direction(const std::string& value) {
  throw error("unitV: " + value + " has magnitude 0, so it has no direction", error_kind::domain);
}

}  // namespace

GiNaC::ex sumsq(const quat& u) { return u[0] * u[0] + u[1] * u[1] + u[2] * u[2] + u[3] * u[3]; }

GiNaC::ex sumsq(const cquat& a) { return sumsq(a.re) + sumsq(a.im); }

GiNaC::ex dot(const quat& u, const quat& v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2] + u[3] * v[3]; }

complex dot(const cquat& a, const cquat& b) {
  // conj(ar + i ai) (br + i bi) = (ar br + ai bi) + i (ar bi - ai br)
  return {dot(a.re, b.re) + dot(a.im, b.im), dot(a.re, b.im) - dot(a.im, b.re)};
}

GiNaC::ex unit_v(const GiNaC::ex& x) {
  if (sym::is_zero(x)) throw_no_direction(format_number(x));
  return x / GiNaC::abs(x);
}

complex unit_v(const complex& z) {
  GiNaC::ex const magnitude2 = z.re * z.re + z.im * z.im;
  if (sym::is_zero(magnitude2)) throw_no_direction(format_number(z));
  GiNaC::ex const magnitude = GiNaC::sqrt(magnitude2);
  return {z.re / magnitude, z.im / magnitude};
}

quat unit_v(const quat& u) {
  GiNaC::ex const s = sumsq(u);
  if (sym::is_zero(s)) throw_no_direction(format_quat(u));
  return scale(1 / GiNaC::sqrt(s), u);
}

cquat unit_v(const cquat& a) {
  GiNaC::ex const s = sumsq(a);
  if (sym::is_zero(s)) throw_no_direction(format_quat(a));
  return scale(1 / GiNaC::sqrt(s), a);
}

GiNaC::ex heronf(const GiNaC::ex& a, const GiNaC::ex& b, const GiNaC::ex& c) {
  GiNaC::ex const p = (a + b + c) / 2;
  GiNaC::ex const radicand = p * (p - a) * (p - b) * (p - c);
  auto no_triangle = [&] {
    throw error(
        "heronf: sides " + format_number(a) + ", " + format_number(b) + ", " + format_number(c) + " form no triangle",
        error_kind::domain);
  };
  // Certified (symbolic/certified.hpp), for sides with roots in them too (sqrt(977), 1, 1); where that cannot decide
  // (a degenerate triangle whose cancellation does not normal()ise to 0), the point is not used.
  std::optional<int> const sign = sign_of(radicand);
  if (sign == -1) no_triangle();
  if (!sign && is_constant(radicand))
    throw error("heronf: whether sides " + format_number(a) + ", " + format_number(b) + ", " + format_number(c) +
                    " form a triangle cannot be decided",
                error_kind::domain);
  return GiNaC::sqrt(radicand);
}

}  // namespace mathc::sym
