// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/prove/definite.hpp"

namespace mathc::proofs {
namespace {

using GiNaC::ex;

/// The sign of a term c*x^(2a)*y^(2b)*... with c rational: +1 or -1; 0 when the term is not of that form.
int even_term_sign(const ex& term) {
  auto even_power = [](const ex& f) {
    return GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::symbol>(f.op(0)) &&
           GiNaC::is_a<GiNaC::numeric>(f.op(1)) && GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_pos_integer() &&
           GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_even();
  };
  if (even_power(term)) return 1;
  if (!GiNaC::is_a<GiNaC::mul>(term)) return 0;
  int sign = 1;
  for (std::size_t k = 0; k < term.nops(); ++k) {
    const ex& f = term.op(k);
    if (GiNaC::is_a<GiNaC::numeric>(f)) {
      GiNaC::numeric const c = GiNaC::ex_to<GiNaC::numeric>(f);
      if (!c.is_rational()) return 0;
      sign = c.is_negative() ? -sign : sign;
    } else if (!even_power(f)) {
      return 0;
    }
  }
  return sign;
}

/// a*x^2 + b*x + c in a single symbol x with b^2 < 4*a*c: no real zero, whatever its terms look like.
bool is_quadratic_without_real_zero(const ex& e) {
  GiNaC::exset symbols;
  for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::symbol>(*it)) symbols.insert(*it);
  if (symbols.size() != 1) return false;
  ex const x = *symbols.begin();
  if (!e.is_polynomial(x) || e.degree(x) != 2) return false;
  ex const disc = GiNaC::pow(e.coeff(x, 1), 2) - 4 * e.coeff(x, 2) * e.coeff(x, 0);
  return GiNaC::is_a<GiNaC::numeric>(disc) && GiNaC::ex_to<GiNaC::numeric>(disc).is_rational() &&
         GiNaC::ex_to<GiNaC::numeric>(disc).is_negative();
}

}  // namespace

sign_form form_of(const ex& f) {
  ex const e = f.expand();
  if (GiNaC::is_a<GiNaC::numeric>(e)) return e.is_zero() ? sign_form::indefinite : sign_form::definite;
  if (is_quadratic_without_real_zero(e)) return sign_form::definite;
  int sign = 0;  // of the non-constant terms, all alike
  GiNaC::numeric constant = 0;
  auto take = [&](const ex& term) {
    if (GiNaC::is_a<GiNaC::numeric>(term)) {
      constant = GiNaC::ex_to<GiNaC::numeric>(term);
      return constant.is_rational();
    }
    int const s = even_term_sign(term);
    if (s == 0 || (sign != 0 && s != sign)) return false;
    sign = s;
    return true;
  };
  if (GiNaC::is_a<GiNaC::add>(e)) {
    for (std::size_t k = 0; k < e.nops(); ++k)
      if (!take(e.op(k))) return sign_form::indefinite;
  } else if (!take(e)) {
    return sign_form::indefinite;
  }
  if (constant.is_zero()) return sign_form::semidefinite;
  return (constant.is_positive() ? 1 : -1) == sign ? sign_form::definite : sign_form::indefinite;
}

std::optional<std::vector<ex>> vanishing_parts(const ex& g) {
  std::vector<ex> out;
  int sign = 0;
  for (std::size_t k = 0; k < (GiNaC::is_a<GiNaC::add>(g) ? g.nops() : 1); ++k) {
    ex const term = GiNaC::is_a<GiNaC::add>(g) ? g.op(k) : g;
    GiNaC::numeric coefficient = 1;
    ex bases = 1;
    bool has_base = false;
    for (std::size_t j = 0; j < (GiNaC::is_a<GiNaC::mul>(term) ? term.nops() : 1); ++j) {
      ex const f = GiNaC::is_a<GiNaC::mul>(term) ? term.op(j) : term;
      if (GiNaC::is_a<GiNaC::numeric>(f)) {
        if (!GiNaC::ex_to<GiNaC::numeric>(f).is_rational()) return std::nullopt;
        coefficient *= GiNaC::ex_to<GiNaC::numeric>(f);
      } else if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::numeric>(f.op(1)) &&
                 GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_pos_integer() &&
                 GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_even() && f.op(0).info(GiNaC::info_flags::rational_polynomial)) {
        bases *= f.op(0);
        has_base = true;
      } else {
        return std::nullopt;
      }
    }
    int const s = coefficient.is_negative() ? -1 : 1;
    if (!has_base || coefficient.is_zero() || (sign != 0 && s != sign)) return std::nullopt;  // a constant: not this
    sign = s;
    out.push_back(bases.expand());
  }
  if (out.size() < 2 && (out.empty() || out[0].is_equal(g))) return std::nullopt;
  return out;
}

}  // namespace mathc::proofs
