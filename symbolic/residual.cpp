// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/residual.cpp: GiNaC::normal() per component; no expand(), which normal() already does to numerators.
#include "symbolic/residual.hpp"

namespace mathc::sym {

GiNaC::ex residual(const GiNaC::ex& lhs, const GiNaC::ex& rhs) { return GiNaC::normal(lhs - rhs); }

complex residual(const complex& lhs, const complex& rhs) {
  return {residual(lhs.re, rhs.re), residual(lhs.im, rhs.im)};
}

quat residual(const quat& lhs, const quat& rhs) {
  return {residual(lhs[0], rhs[0]), residual(lhs[1], rhs[1]), residual(lhs[2], rhs[2]), residual(lhs[3], rhs[3])};
}

cquat residual(const cquat& lhs, const cquat& rhs) { return {residual(lhs.re, rhs.re), residual(lhs.im, rhs.im)}; }

bool is_zero(const GiNaC::ex& x) { return GiNaC::normal(x).is_zero(); }

bool is_zero(const complex& z) { return sym::is_zero(z.re) && sym::is_zero(z.im); }

bool is_zero(const quat& u) {
  return sym::is_zero(u[0]) && sym::is_zero(u[1]) && sym::is_zero(u[2]) && sym::is_zero(u[3]);
}

bool is_zero(const cquat& a) { return sym::is_zero(a.re) && sym::is_zero(a.im); }

}  // namespace mathc::sym
