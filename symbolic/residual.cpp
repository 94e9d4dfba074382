// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/residual.cpp: GiNaC::normal() per component; no expand(), which normal() already does to numerators.
#include "symbolic/residual.hpp"

#include <exception>

namespace mathc::sym {

GiNaC::ex residual(const GiNaC::ex& lhs, const GiNaC::ex& rhs) { return GiNaC::normal(lhs - rhs); }

complex residual(const complex& lhs, const complex& rhs) {
  return {residual(lhs.re, rhs.re), residual(lhs.im, rhs.im)};
}

quat residual(const quat& lhs, const quat& rhs) {
  return {residual(lhs[0], rhs[0]), residual(lhs[1], rhs[1]), residual(lhs[2], rhs[2]), residual(lhs[3], rhs[3])};
}

cquat residual(const cquat& lhs, const cquat& rhs) { return {residual(lhs.re, rhs.re), residual(lhs.im, rhs.im)}; }

namespace {

void collect_symbols(const GiNaC::ex& e, GiNaC::exset& out) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) out.insert(e);
  for (std::size_t k = 0; k < e.nops(); ++k) collect_symbols(e.op(k), out);
}

/// True when x is a number other than 0 at one rational point, exactly: then it is not identically 0. normal()
/// of a large quotient can take GiNaC's modular gcd minutes (qinv(qinv(B*A)) in default mode: 0.1 s in some runs,
/// over a minute in others), whereas most values that are not 0 show it at the first point.
bool is_nonzero_somewhere(const GiNaC::ex& x) {
  GiNaC::exset symbols;
  collect_symbols(x, symbols);
  GiNaC::exmap point;
  long n = 0;
  for (const auto& s : symbols) {  // distinct, unremarkable rationals: 3/8, 5/9, 7/10, ...
    ++n;
    point[s] = GiNaC::numeric(2 * n + 1, n + 7);
  }
  try {
    GiNaC::ex const at = x.subs(point, GiNaC::subs_options::no_pattern);
    return GiNaC::is_a<GiNaC::numeric>(at) && !at.is_zero();
  } catch (const std::exception&) {  // a pole at the point decides nothing
    return false;
  }
}

/// e as a number at `digits` significant digits, or nullopt when it is not a real number.
std::optional<GiNaC::numeric> value_at(const GiNaC::ex& e, int digits) {
  long const saved = GiNaC::Digits;
  GiNaC::Digits = digits;
  GiNaC::ex const v = GiNaC::evalf(e);
  GiNaC::Digits = saved;
  if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) return std::nullopt;
  return GiNaC::ex_to<GiNaC::numeric>(v);
}

bool has_symbols(const GiNaC::ex& e) {
  GiNaC::exset symbols;
  collect_symbols(e, symbols);
  return !symbols.empty();
}

}  // namespace

namespace {

/// The sign of `e` from its values at 60 and 120 digits when they agree to 6 digits, else nullopt.
std::optional<int> stable_sign(const GiNaC::ex& e) {
  auto const coarse = value_at(e, 60), fine = value_at(e, 120);
  if (!coarse || !fine || fine->is_zero()) return std::nullopt;
  // Compared in CLN's floats: a value such as 1e-400 does not underflow to 0 there.
  if (GiNaC::abs(*coarse - *fine) > GiNaC::numeric(1, 1000000) * GiNaC::abs(*fine)) return std::nullopt;
  return fine->is_negative() ? -1 : 1;
}

}  // namespace

std::optional<int> sign_of(const GiNaC::ex& x) {
  if (has_symbols(x)) return std::nullopt;
  if (GiNaC::is_a<GiNaC::numeric>(x) && GiNaC::ex_to<GiNaC::numeric>(x).is_rational())
    return x.is_zero() ? 0 : GiNaC::ex_to<GiNaC::numeric>(x).is_negative() ? -1 : 1;
  // As written first: normal() can expand (sqrt(2)-1)^200 into a + b*sqrt(2) with a, b near 1e76, whose
  // difference no number of digits near 60 resolves.
  if (std::optional<int> const s = stable_sign(x)) return s;
  GiNaC::ex const n = GiNaC::normal(x);
  if (n.is_zero()) return 0;
  if (GiNaC::is_a<GiNaC::numeric>(n) && GiNaC::ex_to<GiNaC::numeric>(n).is_rational())
    return GiNaC::ex_to<GiNaC::numeric>(n).is_negative() ? -1 : 1;
  return stable_sign(n);
}

bool is_exactly_zero(const GiNaC::ex& x) {
  if (has_symbols(x)) return sym::is_zero(x);
  return sign_of(x) == 0;
}

bool is_zero(const GiNaC::ex& x) {
  if (GiNaC::is_a<GiNaC::numeric>(x)) return x.is_zero();
  if (!has_symbols(x)) {
    std::optional<int> const s = sign_of(x);
    return !s || *s == 0;
  }
  if (is_nonzero_somewhere(x)) return false;
  return GiNaC::normal(x).is_zero();
}

bool is_zero(const complex& z) { return sym::is_zero(z.re) && sym::is_zero(z.im); }

bool is_zero(const quat& u) {
  return sym::is_zero(u[0]) && sym::is_zero(u[1]) && sym::is_zero(u[2]) && sym::is_zero(u[3]);
}

bool is_zero(const cquat& a) { return sym::is_zero(a.re) && sym::is_zero(a.im); }

}  // namespace mathc::sym
