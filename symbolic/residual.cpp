// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/residual.cpp: GiNaC::normal() per component; no expand(), which normal() already does to numerators.
#include "symbolic/residual.hpp"

#include "core/lang/error.hpp"
#include "symbolic/format.hpp"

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

}  // namespace

bool is_exactly_zero(const GiNaC::ex& x) {
  if (!is_constant(x)) return sym::is_zero(x);
  return is_zero_constant(x) == true;
}

bool is_zero(const GiNaC::ex& x) {
  if (GiNaC::is_a<GiNaC::numeric>(x)) return x.is_zero();
  if (!!is_constant(x)) {
    if (std::optional<bool> const zero = is_zero_constant(x)) return *zero;
    throw error("whether " + format_number(x) + " is 0 cannot be decided (about " + approximate(x) + ")",
                error_kind::domain);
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
