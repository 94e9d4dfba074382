// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/exact.hpp"

#include "core/lang/diagnostic.hpp"
#include "proofs/sides.hpp"
#include "symbolic/format.hpp"
#include "symbolic/symbolic_backend.hpp"

#include <ginac/ginac.h>

#include <sstream>

namespace mathc::proofs {
namespace {

using lang::symbolic_backend;

symbolic_backend::value exact_input(const binding& b, const input_value& v) {
  symbolic_backend::value out;
  out.rows = 1;
  out.cols = v.components.size();
  out.complex = v.complex;
  for (const auto& z : v.components) out.elements.push_back({sym::from_numeric(z.real()), sym::from_numeric(z.imag())});
  (void)b;
  return out;
}

std::string print(const GiNaC::ex& e) { return sym::format_stable(e); }

/// `re`, `im*i`, or `re+im*i`.
std::string print(const GiNaC::ex& re, const GiNaC::ex& im) {
  if (im.is_zero()) return print(re);
  std::string const i = print(im) + "*i";
  if (re.is_zero()) return i;
  return print(re) + (i[0] == '-' ? "" : "+") + i;
}

/// Whether `e`, free of symbols, is 0: normal() first, then 60 digits against the scale of the sides.
bool vanishes(const GiNaC::ex& e, double scale) {
  GiNaC::ex const n = GiNaC::normal(e);
  if (n.is_zero()) return true;
  if (GiNaC::is_a<GiNaC::numeric>(n) && GiNaC::ex_to<GiNaC::numeric>(n).is_rational()) return false;
  long const saved = GiNaC::Digits;
  GiNaC::Digits = 60;
  GiNaC::ex const x = GiNaC::evalf(GiNaC::abs(n));
  GiNaC::Digits = saved;
  if (!GiNaC::is_a<GiNaC::numeric>(x)) return false;
  return GiNaC::ex_to<GiNaC::numeric>(x).to_double() <= 1e-40 * (1 + scale);
}

}  // namespace

exact_result exact_at(const identity& id, const point& p) {
  exact_result out;
  symbolic_backend backend;
  sides<symbolic_backend> s;
  try {
    s = evaluate_sides(backend, id, [&](const binding& b, std::size_t k) { return exact_input(b, p[k]); });
  } catch (const lang::eval_error& e) {
    if (!e.domain()) throw;
    return {false, false, {}, e.what()};
  } catch (const domain_error& e) {
    return {false, false, {}, e.what()};
  }
  double scale = 0;
  for (const auto* side : {&s.lhs, &s.rhs})
    for (const auto& e : side->elements) {
      GiNaC::ex const x = GiNaC::evalf(GiNaC::abs(e.re) + GiNaC::abs(e.im));
      if (GiNaC::is_a<GiNaC::numeric>(x)) scale = std::max(scale, GiNaC::ex_to<GiNaC::numeric>(x).to_double());
    }
  out.zero = true;
  for (std::size_t k = 0; k < s.lhs.size(); ++k) {
    GiNaC::ex const re = GiNaC::normal(s.lhs.elements[k].re - s.rhs.elements[k].re);
    GiNaC::ex const im = GiNaC::normal(s.lhs.elements[k].im - s.rhs.elements[k].im);
    bool const zero = vanishes(re, scale) && vanishes(im, scale);
    out.zero = out.zero && zero;
    out.difference.push_back(zero ? "0" : print(re, im));
  }
  return out;
}

}  // namespace mathc::proofs
