// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/prove/roots.hpp"

#include "proofs/prove/polynomial.hpp"

#include <algorithm>

namespace mathc::proofs {

using GiNaC::ex;

ex root_set::operator()(const ex& e) {
  if (GiNaC::is_a<GiNaC::symbol>(e) || GiNaC::is_a<GiNaC::numeric>(e)) return e;
  // Each node is replaced once: a residual repeats its roots in every term, and its tree shares subexpressions, so
  // that a walk without this would be exponential in its depth. The roots only grow, and a root's radicand never
  // changes in this set (substituted() makes another), so an answer stays right.
  if (auto const it = replaced_.find(e); it != replaced_.end()) return it->second;
  ex out;
  if (!GiNaC::is_a<GiNaC::power>(e)) {
    out = e.map(*this);
  } else {
    ex const base = e.op(0).map(*this);
    ex const exponent = e.op(1);
    if (GiNaC::is_a<GiNaC::numeric>(exponent) && GiNaC::ex_to<GiNaC::numeric>(exponent).is_rational() &&
        GiNaC::ex_to<GiNaC::numeric>(exponent).denom() == 2)
      out = GiNaC::pow(root_of(base), GiNaC::ex_to<GiNaC::numeric>(exponent).numer());
    else
      out = GiNaC::pow(base, exponent.map(*this));
  }
  return replaced_[e] = out;
}

// An existing t when `base` equals its radicand as a rational function, 1/t when it equals the radicand's
// reciprocal (normal() writes both forms; sqrt(1/f) = 1/sqrt(f) for the principal roots of f > 0), else a new t.
ex root_set::root_of(const ex& base) {
  ex const radicand = GiNaC::normal(base);
  for (const auto& r : roots_) {
    if (GiNaC::normal(r.radicand - radicand).is_zero()) return r.t;
    if (GiNaC::normal(r.radicand * radicand - 1).is_zero()) return 1 / r.t;
  }
  roots_.push_back({GiNaC::symbol("t" + std::to_string(roots_.size())), radicand});
  return roots_.back().t;
}

ex root_set::reduce(ex n) const {
  for (auto it = roots_.rbegin(); it != roots_.rend(); ++it) {
    ex const r = GiNaC::normal(it->radicand);
    ex const q = GiNaC::denom(r);
    n = n.expand();
    // Where q vanishes the root is undefined; a relation that is not q*t^2 - p with p and q free of t would
    // reduce nothing soundly (prem takes q for its leading coefficient).
    if (q.is_zero() || q.has(it->t) || GiNaC::numer(r).has(it->t) || n.degree(it->t) < 2) continue;
    n = GiNaC::prem(n, q * GiNaC::pow(it->t, 2) - GiNaC::numer(r), it->t);
  }
  return n.expand();
}

std::pair<ex, ex> root_set::reduced_fraction(const ex& e) {
  ex const f = GiNaC::normal((*this)(e));
  return {reduce(GiNaC::numer(f)), GiNaC::denom(f)};
}

bool root_set::vanishes(const ex& n, std::size_t depth) const {
  ex const r = reduce(n);
  if (r.is_zero()) return true;
  if (!has_roots(r) || depth == 0) return false;
  auto check = [&](ex f) {
    if (GiNaC::is_a<GiNaC::power>(f)) f = f.op(0);
    return has_roots(f) && factor_vanishes(f.expand(), depth - 1);
  };
  if (auto const factors = polynomial_factors(r)) {
    return std::any_of(factors->begin(), factors->end(), [&](const auto& f) { return check(f.first); });
  }
  ex const factored = GiNaC::factor(r);
  if (!GiNaC::is_a<GiNaC::mul>(factored)) return check(factored);
  for (std::size_t k = 0; k < factored.nops(); ++k)
    if (check(factored.op(k))) return true;
  return false;
}

// h = a*t + b with a, b free of t, t the outermost root in h. With t >= 0: if a*t and -b have one sign, then
// a*t = -b follows from (a*t)^2 = b^2, which is a^2*p - b^2*q = 0 for t^2 = p/q. That polynomial has the roots of
// a and b (inner to t) and of p/q (inner too) but not t, so the recursion ends: eliminating an inner root first
// could bring t back through its radicand.
bool root_set::factor_vanishes(const ex& h, std::size_t depth) const {
  std::optional<ex> const squared = squared_of_one_sign(h);
  return squared && vanishes(*squared, depth);
}

const root_set::root* root_set::outermost_linear(const ex& h) const {
  auto const outermost = std::find_if(roots_.rbegin(), roots_.rend(), [&](const root& r) { return h.has(r.t); });
  if (outermost == roots_.rend() || !h.is_polynomial(outermost->t) || h.degree(outermost->t) != 1) return nullptr;
  return &*outermost;
}

std::optional<ex> root_set::squared_of_one_sign(const ex& h) const {
  const root* t = outermost_linear(h);
  if (!t) return std::nullopt;
  ex const a = h.coeff(t->t, 1), b = h.coeff(t->t, 0);
  if (!((nonnegative(a) && nonnegative(-b)) || (nonnegative(-a) && nonnegative(b)))) return std::nullopt;
  ex const r = GiNaC::normal(t->radicand);
  return (GiNaC::pow(a, 2) * GiNaC::numer(r) - GiNaC::pow(b, 2) * GiNaC::denom(r)).expand();
}

std::optional<ex> root_set::linear_root(const ex& h) const {
  const root* t = outermost_linear(h);
  return t ? std::optional<ex>(t->t) : std::nullopt;
}

std::optional<ex> root_set::equivalent_polynomial(const ex& h) const {
  std::optional<ex> const p = squared_of_one_sign(h);
  if (!p || has_roots(*p)) return std::nullopt;
  return p;
}

bool root_set::nonnegative_terms(const ex& e) const {
  auto is_radicand = [&](const ex& f) { return known_nonnegative(f); };
  auto factor_ok = [&](const ex& f) {
    if (GiNaC::is_a<GiNaC::symbol>(f)) return is_root(f) || is_radicand(f);
    if (!GiNaC::is_a<GiNaC::power>(f) || !GiNaC::is_a<GiNaC::numeric>(f.op(1))) return is_radicand(f);
    GiNaC::numeric const k = GiNaC::ex_to<GiNaC::numeric>(f.op(1));
    if (!k.is_pos_integer()) return false;
    if (is_root(f.op(0)) || is_radicand(f.op(0))) return true;
    return k.is_even() && GiNaC::is_a<GiNaC::symbol>(f.op(0));
  };
  auto term_ok = [&](const ex& term) {
    if (GiNaC::is_a<GiNaC::numeric>(term)) {
      GiNaC::numeric const c = GiNaC::ex_to<GiNaC::numeric>(term);
      return c.is_rational() && !c.is_negative();
    }
    if (!GiNaC::is_a<GiNaC::mul>(term)) return factor_ok(term);
    for (std::size_t k = 0; k < term.nops(); ++k) {
      const ex& f = term.op(k);
      if (GiNaC::is_a<GiNaC::numeric>(f)) {
        GiNaC::numeric const c = GiNaC::ex_to<GiNaC::numeric>(f);
        if (!c.is_rational() || c.is_negative()) return false;
      } else if (!factor_ok(f)) {
        return false;
      }
    }
    return true;
  };
  if (!GiNaC::is_a<GiNaC::add>(e)) return term_ok(e);
  for (std::size_t k = 0; k < e.nops(); ++k)
    if (!term_ok(e.op(k))) return false;
  return true;
}

// A radicand is >= 0 wherever its root is defined, as a root is: k*sqrt(k) >= 0.
bool root_set::known_nonnegative(const ex& f) const {
  if (std::any_of(roots_.begin(), roots_.end(), [&](const root& r) { return r.radicand.is_equal(f); })) return true;
  ex const expanded = f.expand();
  return std::any_of(nonnegative_.begin(), nonnegative_.end(), [&](const ex& n) { return n.is_equal(expanded); });
}

bool root_set::nonnegative(const ex& e) const {
  ex const expanded = e.expand();
  if (nonnegative_terms(expanded) || known_nonnegative(expanded)) return true;
  if (!expanded.info(GiNaC::info_flags::polynomial)) return false;
  ex const factored = GiNaC::factor(expanded);
  if (!GiNaC::is_a<GiNaC::mul>(factored)) return false;
  for (std::size_t k = 0; k < factored.nops(); ++k) {
    ex const f = factored.op(k);
    bool const even_power = GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::numeric>(f.op(1)) &&
                            GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_even();
    bool const known = known_nonnegative(GiNaC::is_a<GiNaC::power>(f) ? f.op(0) : f);
    if (!even_power && !known && !nonnegative_terms(f.expand())) return false;
  }
  return true;
}

std::optional<ex> root_set::without_roots(ex h) const {
  h = reduce(h);
  for (auto it = roots_.rbegin(); it != roots_.rend(); ++it) {
    if (!h.has(it->t)) continue;
    if (!h.is_polynomial(it->t) || h.degree(it->t) != 1) return std::nullopt;
    ex const a = h.coeff(it->t, 1), b = h.coeff(it->t, 0), r = GiNaC::normal(it->radicand);
    h = reduce((GiNaC::pow(a, 2) * GiNaC::numer(r) - GiNaC::pow(b, 2) * GiNaC::denom(r)).expand());
  }
  return h;
}

std::optional<root_set> root_set::substituted(const ex& x, const ex& value) const {
  root_set out = *this;
  out.replaced_.clear();  // its radicands change
  bool const value_has_roots = has_roots(value);
  for (auto& r : out.roots_) {
    if (!r.radicand.has(x)) continue;
    if (value_has_roots) return std::nullopt;
    r.radicand = GiNaC::normal(r.radicand.subs(x == value));
  }
  for (auto& n : out.nonnegative_) n = GiNaC::normal(n.subs(x == value)).expand();
  return out;
}

ex root_set::restore(ex e) const {
  for (auto it = roots_.rbegin(); it != roots_.rend(); ++it) e = e.subs(it->t == GiNaC::sqrt(it->radicand));
  return e;
}

bool root_set::has_roots(const ex& e) const {
  for (const auto& r : roots_)
    if (e.has(r.t)) return true;
  return false;
}

bool root_set::is_root(const ex& e) const {
  for (const auto& r : roots_)
    if (e.is_equal(r.t)) return true;
  return false;
}

}  // namespace mathc::proofs
