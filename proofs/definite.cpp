// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/definite.hpp"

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

}  // namespace

sign_form form_of(const ex& f) {
  ex const e = f.expand();
  if (GiNaC::is_a<GiNaC::numeric>(e)) return e.is_zero() ? sign_form::indefinite : sign_form::definite;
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

}  // namespace mathc::proofs
