// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/exact/exact.hpp"

#include "core/lang/diagnostic.hpp"
#include "proofs/identity/sides.hpp"
#include "symbolic/print.hpp"
#include "symbolic/residual.hpp"
#include "symbolic/symbolic_backend.hpp"

#include "core/format.hpp"

#include <ginac/ginac.h>

#include <sstream>
#include <unordered_set>


namespace mathc::proofs {
namespace {

using sym::symbolic_backend;

/// A number free of symbols, as `expand` prints it.
std::string print(const GiNaC::ex& e) { return sym::print(e, sym::print_style::text, {}); }

/// The imaginary part as Math-c writes it, as core/format.hpp prints a double's: `4i`, `-1i`, `3i/4` (not `3/4i`,
/// which Math-c reads as 3/(4i)), `sqrt(2)*i`, `(1+sqrt(2))*i`.
std::string print_imaginary(const GiNaC::ex& im) {
  if (GiNaC::is_a<GiNaC::numeric>(im) && GiNaC::ex_to<GiNaC::numeric>(im).is_rational()) {
    GiNaC::numeric const n = GiNaC::ex_to<GiNaC::numeric>(im);
    std::string const over = n.is_integer() ? "" : "/" + print(n.denom());
    return print(n.numer()) + "i" + over;
  }
  return (GiNaC::is_a<GiNaC::add>(im) ? "(" + print(im) + ")" : print(im)) + "*i";
}

/// `re`, `4i`, or `re+4i`: one number in Math-c's notation.
std::string print(const GiNaC::ex& re, const GiNaC::ex& im) {
  if (im.is_zero()) return print(re);
  std::string const i = print_imaginary(im);
  if (re.is_zero()) return i;
  return print(re) + (i[0] == '-' ? "" : "+") + i;
}

/// `x`, real and free of symbols, to 6 significant digits, from a certified ball (GiNaC's evalf() rounds
/// (1 + sqrt(2)*1e-150)^1e150 to 1); past a double's range, in Arb's notation (`1.12809e+446`).
std::string decimal(const GiNaC::ex& x, int digits) {
  if (std::optional<double> const d = sym::to_double(x)) return num::format_number(*d, digits);
  return sym::approximate(x);
}

/// `re+im i` as Math-c prints a number, to `digits` significant digits.
std::string decimal(const GiNaC::ex& re, const GiNaC::ex& im, int digits = num::short_digits) {
  if (im.is_zero()) return decimal(re, digits);
  std::string const i = decimal(im, digits) + "i";
  if (re.is_zero()) return i;
  return decimal(re, digits) + (i[0] == '-' ? "" : "+") + i;
}

/// The sides' decimals, with the digits they need to differ where they do (-3 and -3000003/1000000 are -3 at 6).
void add_decimals(const sides<symbolic_backend>& s, bool zero, sides_at& out) {
  for (int digits = num::short_digits;; ++digits) {
    out.lhs_decimal.clear();
    out.rhs_decimal.clear();
    for (std::size_t k = 0; k < s.lhs.size(); ++k) {
      out.lhs_decimal.push_back(decimal(s.lhs.elements[k].re, s.lhs.elements[k].im, digits));
      out.rhs_decimal.push_back(decimal(s.rhs.elements[k].re, s.rhs.elements[k].im, digits));
    }
    if (zero || out.lhs_decimal != out.rhs_decimal || digits == num::long_digits + 1) return;
  }
}

/// A point at which a decision about a constant was undecided is not used: it is neither a counterexample nor a
/// confirmation, and the reason names the constant.
exact_result undecided(const GiNaC::ex& e, const char* what) {
  return {false, false, false, {}, std::string("whether ") + what + " " + print(e) + " is 0 cannot be decided (about " +
                                       sym::approximate(e) + ")", {}};
}

exact_result compare_exactly(const sides<symbolic_backend>& s);

/// Whether `e` has a power above 64 of something other than a number: normal() would expand it, and
/// (1+sqrt(2))^3000*(sqrt(2)-1)^3000 into millions of terms.
bool has_large_power(const GiNaC::ex& e, std::unordered_set<const GiNaC::basic*>& seen) {
  if (e.nops() == 0 || !seen.insert(&GiNaC::ex_to<GiNaC::basic>(e)).second) return false;  // shared nodes once
  if (GiNaC::is_a<GiNaC::power>(e) && !GiNaC::is_a<GiNaC::numeric>(e.op(0)) && GiNaC::is_a<GiNaC::numeric>(e.op(1)) &&
      GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(e.op(1))) > 64)
    return true;
  for (std::size_t k = 0; k < e.nops(); ++k)
    if (has_large_power(e.op(k), seen)) return true;
  return false;
}

bool has_large_power(const GiNaC::ex& e) {
  std::unordered_set<const GiNaC::basic*> seen;
  return has_large_power(e, seen);
}

/// A value free of symbols in a simpler form for its text (sqrt(8)/2 is sqrt(2)), where normal() is cheap; the
/// decision whether it is 0 is certified either way.
GiNaC::ex tidy(const GiNaC::ex& e) { return has_large_power(e) ? e : GiNaC::normal(e); }

template <class Input>
exact_result evaluate_exactly(const identity& id, Input input) {
  symbolic_backend backend;
  sides<symbolic_backend> s;
  try {
    s = evaluate_sides(backend, id, input);
  } catch (const error& e) {
    if (e.kind() != error_kind::domain) throw;
    return {false, false, false, {}, e.what(), {}};
  }
  try {
    return compare_exactly(s);
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {  // a step of GiNaC or CLN that failed decides nothing at this point
    return {false, false, false, {}, "the exact evaluation failed: " + message_of(e), {}};
  }
}

exact_result compare_exactly(const sides<symbolic_backend>& s) {
  exact_result out;
  out.zero = true;
  for (std::size_t k = 0; k < s.lhs.size(); ++k) {
    GiNaC::ex const re = tidy(s.lhs.elements[k].re - s.rhs.elements[k].re);
    GiNaC::ex const im = tidy(s.lhs.elements[k].im - s.rhs.elements[k].im);
    std::optional<bool> const re_zero = sym::is_zero_constant(re), im_zero = sym::is_zero_constant(im);
    if (!re_zero) return undecided(re, "LHS - RHS");
    if (!im_zero) return undecided(im, "LHS - RHS");
    bool const zero = *re_zero && *im_zero;
    out.zero = out.zero && zero;
    out.difference.push_back(zero ? "0" : print(re, im));
    out.sides.difference_decimal.push_back(zero ? "0" : decimal(re, im));
    const auto& l = s.lhs.elements[k];
    const auto& r = s.rhs.elements[k];
    out.sides.lhs.push_back(print(tidy(l.re), tidy(l.im)));
    out.sides.rhs.push_back(print(tidy(r.re), tidy(r.im)));
  }
  add_decimals(s, out.zero, out.sides);
  if (s.given_lhs) {
    for (std::size_t k = 0; k < s.given_lhs->size(); ++k) {
      for (const GiNaC::ex& g : {GiNaC::ex(s.given_lhs->elements[k].re - s.given_rhs->elements[k].re),
                                 GiNaC::ex(s.given_lhs->elements[k].im - s.given_rhs->elements[k].im)}) {
        std::optional<bool> const on = sym::is_zero_constant(g);
        if (!on) return undecided(g, "the condition's");
        out.on_condition = out.on_condition && *on;
      }
    }
  }
  return out;
}

}  // namespace

exact_result exact_at(const identity& id, const point& p) {
  return evaluate_exactly(id, [&](const binding&, std::size_t k) {
    symbolic_backend::value out;
    out.rows = 1;
    out.cols = p[k].components.size();
    out.complex = p[k].complex;
    for (const auto& z : p[k].components)
      out.elements.push_back({sym::from_numeric(z.real()), sym::from_numeric(z.imag())});
    return out;
  });
}

exact_result exact_at(const identity& id, const GiNaC::exmap& values) {
  return evaluate_exactly(id, [&](const binding& b, std::size_t) {
    symbolic_backend::value v = sym::symbolic_input(b.name, b.kind);
    for (auto& e : v.elements) {
      e.re = e.re.subs(values);
      e.im = e.im.subs(values);
      if (!sym::is_constant(e.re) || !sym::is_constant(e.im))
        throw error("exact_at: no value for a component of " + b.name);
    }
    return v;
  });
}

point as_point(const identity& id, const GiNaC::exmap& values) {
  point out;
  for (const auto& b : id.scope) {
    if (b->from != binding::source::input) continue;
    symbolic_backend::value const v = sym::symbolic_input(b->name, b->kind);
    input_value in{b->name, v.complex, {}, {}};
    bool exact = true;
    for (const auto& e : v.elements) {
      GiNaC::ex const re = e.re.subs(values), im = e.im.subs(values);
      num::complex const z(sym::to_numeric(re), sym::to_numeric(im));
      exact = exact && (sym::from_numeric(z.real()) - re).is_zero() && (sym::from_numeric(z.imag()) - im).is_zero();
      in.components.push_back(z);
      in.exact.push_back(print(re, im));
    }
    if (exact) in.exact.clear();
    out.push_back(std::move(in));
  }
  return out;
}

std::vector<GiNaC::ex> input_symbols(const identity& id) {
  std::vector<GiNaC::ex> out;
  for (const auto& b : id.scope) {
    if (b->from != binding::source::input) continue;
    for (const auto& e : sym::symbolic_input(b->name, b->kind).elements) {
      if (GiNaC::is_a<GiNaC::symbol>(e.re)) out.push_back(e.re);
      if (GiNaC::is_a<GiNaC::symbol>(e.im)) out.push_back(e.im);
    }
  }
  return out;
}

}  // namespace mathc::proofs
