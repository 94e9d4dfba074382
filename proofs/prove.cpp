// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/prove.hpp"

#include "proofs/degree.hpp"
#include "proofs/evidence.hpp"

#include "core/lang/error.hpp"
#include "core/lang/diagnostic.hpp"
#include "proofs/condition.hpp"
#include "proofs/definite.hpp"
#include "proofs/fraction.hpp"
#include "proofs/polynomial.hpp"
#include "proofs/verdict.hpp"
#include "proofs/roots.hpp"
#include "proofs/sides.hpp"
#include "proofs/variety.hpp"
#include "symbolic/certified.hpp"
#include "symbolic/print.hpp"
#include "symbolic/symbolic_backend.hpp"

#include <ginac/ginac.h>

#include <algorithm>
#include <cstdio>
#include <set>
#include <unordered_set>

namespace mathc::proofs {
namespace {

using GiNaC::ex;
using sym::symbolic_backend;

/// `sumsq(X) - sumsq(Y)` or `sumsq(X) - c` when `f` is that, up to sign, for the identity's quaternion inputs.
std::optional<std::string> recognise(const identity& id, const ex& f) {
  std::vector<std::pair<std::string, ex>> norms;
  for (const auto& b : id.scope)
    if (b->from == binding::source::input && lang::components(b->kind) == 4) {
      symbolic_backend::value const v = sym::symbolic_input(b->name, b->kind);
      ex re = 0, im = 0;
      for (const auto& e : v.elements) re += GiNaC::pow(e.re, 2), im += GiNaC::pow(e.im, 2);
      if (b->kind == lang::input_kind::quat) {
        norms.emplace_back(b->name, re);
      } else {
        norms.emplace_back("real(" + b->name + ")", re);
        norms.emplace_back("imag(" + b->name + ")", im);
      }
    }
  for (const auto& [x, nx] : norms)
    for (int sign : {1, -1}) {
      ex const c = (nx - sign * f).expand();  // f = ±(nx - c)
      if (GiNaC::is_a<GiNaC::numeric>(c) && !c.is_zero()) {
        GiNaC::numeric const n = GiNaC::ex_to<GiNaC::numeric>(c);
        return "sumsq(" + x + ") " + (n.is_negative() ? "+ " : "- ") + sym::print(GiNaC::abs(n), sym::print_style::text, {});
      }
    }
  for (const auto& [x, nx] : norms)
    for (const auto& [y, ny] : norms) {
      if (x == y) continue;
      if ((f - (nx - ny)).expand().is_zero() || (f + (nx - ny)).expand().is_zero())
        return "sumsq(" + x + ") - sumsq(" + y + ")";
    }
  return std::nullopt;
}

/// The exact points of a proof's check and of its conditions are fixed by the identity's name: reports repeat.
std::uint64_t check_seed(const identity& id) { return identity_seed(0x5ec0d, id); }

/// The factors of `g` that could be conditions: non-constant, polynomial in the inputs, free of roots (a factor
/// with a root in it restates the identity), and not definite or semidefinite (no real zero, or zeros only where
/// inputs are 0).
std::vector<ex> candidate_factors(const ex& g, const root_set& roots) {
  std::vector<ex> out;
  auto take = [&](const ex& f) {
    if (f.info(GiNaC::info_flags::rational_polynomial) && form_of(f) == sign_form::indefinite &&
        std::none_of(out.begin(), out.end(), [&](const ex& o) { return o.is_equal(f) || o.is_equal(-f); }))
      out.push_back(f);
  };
  for (const ex& f : irreducible_factors(g)) {
    if (!roots.has_roots(f)) {
      take(f);
    } else if (std::optional<ex> const p = roots.equivalent_polynomial(f)) {
      // A root factor that vanishes exactly where a polynomial does: sqrt(s) - 1 is the condition s - 1.
      for (const ex& q : irreducible_factors(*p)) take(q);
    }
  }
  return out;
}

/// Whether `e` has a power whose exponent has inputs in it (k^(m + 1/2), (-1)^k): such a power behaves at integer
/// points as it does nowhere else. Each shared node is visited once: the sides are small graphs of large trees.
bool integers_special(const ex& e, std::unordered_set<const GiNaC::basic*>& seen) {
  if (!seen.insert(&GiNaC::ex_to<GiNaC::basic>(e)).second) return false;
  if (GiNaC::is_a<GiNaC::power>(e) && !sym::is_constant(e.op(1))) return true;
  for (std::size_t k = 0; k < e.nops(); ++k)
    if (integers_special(e.op(k), seen)) return true;
  return false;
}

bool integers_are_special(const sides<symbolic_backend>& s) {
  std::unordered_set<const GiNaC::basic*> seen;
  for (const auto* side : {&s.lhs, &s.rhs})
    for (const auto& e : side->elements)
      if (integers_special(e.re, seen) || integers_special(e.im, seen)) return true;
  return false;
}

std::string joined(const std::vector<std::string>& parts) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : ", ") + p;
  return out;
}

std::string plural(std::size_t n, const char* word) { return std::to_string(n) + " " + word + (n == 1 ? "" : "s"); }

/// The second check applied to a proof: an unsound step is an error; a `given` without a real point where the
/// identity is defined proves nothing.
void apply_check(const identity& id, bool on_condition, bool fractions, proof& out) {
  exact_check const c = check_exactly(id, on_condition, fractions);
  if (c.counter) {
    out.outcome = proof::status::error;
    out.counter = c.counter;
    out.message = "internal error: the symbolic proof says LHS - RHS = 0, but at " +
                  format_inputs(c.counter->inputs) + " it is exactly [" + joined(c.counter->difference) +
                  "]; a step of the prover is unsound: please report it";
  } else if (c.points == 0 && on_condition) {
    // Not found is not none: a condition is said to have no real point only where that is shown (definite).
    out.outcome = proof::status::unknown;
    out.notes.push_back("the symbolic proof could not be checked: no real point of the condition was found where "
                        "the identity is defined, and a condition without one proves nothing");
  } else if (c.points == 0) {
    // Defined at no exact point (k/(cos(k)^2 + sin(k)^2 - 1)): what trials in doubles see there is rounding.
    out.outcome = proof::status::error;
    out.message = "undefined at every exact point tried; where the trials in doubles found values, they are rounding";
  } else {
    out.notes.push_back("checked exactly at " + plural(c.points, "random point") + (on_condition ? " on the condition" : ""));
  }
}

}  // namespace

exact_check check_exactly(const identity& id, bool on_condition, bool fractions) {
  std::vector<exact_sample> const points = on_condition ? samples_on(id, condition_equations(id), check_seed(id), 2, 30)
                                                        : samples(id, check_seed(id), 3, 30);
  exact_check out;
  out.points = points.size();
  for (const auto& s : points)
    if (!s.value.zero) {
      out.counter = counterexample_at(id, s);
      return out;
    }
  if (on_condition || !fractions) return out;
  // A step may hold at integers only (k^(m + 1/2) taken for a root of k >= 0 is one at m = 1/2, k < 0): where
  // integers are special, fractions are tried as well.
  random_evaluation const halves = evaluate_randomly(id, check_seed(id) + 1, 6, 4, true);
  out.points += halves.points;
  out.counter = halves.counter;
  return out;
}

std::optional<std::string> proof::condition() const {
  if (condition_factors.empty()) return std::nullopt;
  std::string text;
  for (const auto& f : condition_factors)
    text += (text.empty() ? "" : " * ") + (condition_factors.size() > 1 && f.terms > 1 ? "(" + f.text + ")" : f.text);
  return text;
}

namespace {

proof prove_unguarded(const identity& id, double max_terms) {
  forget_factors();  // what an identity uses does not depend on those a worker decided before it
  proof out;
  // Every part is expanded by FLINT, stopped past --max-terms terms: exact random points decide in microseconds
  // what a larger expansion would take minutes or gigabytes for. The estimate bounds the expansion, often far above
  // it where terms combine (sumsq of a product with a repeated factor: 1800 terms, estimated at 131072); where it
  // is above --max-terms, nothing without a limit is tried (GiNaC's expansion, normal()). Only for rational
  // residuals, where the estimate is a product of sums.
  std::optional<size_estimate> const size = estimate_size(id);
  bool const large = size && size->degree && size->terms > max_terms;
  // `why`, with %1 the estimate and %2 the limit.
  auto decline = [&](std::string why) {
    char estimate[32], limit[32];
    std::snprintf(estimate, sizeof estimate, size ? "%.3g" : "unknown", size ? size->terms : 0.0);
    std::snprintf(limit, sizeof limit, "%.15g", max_terms);
    why.replace(why.find("%1"), 2, estimate);
    why.replace(why.find("%2"), 2, limit);
    out.outcome = proof::status::declined;
    out.message = why;
    return out;
  };
  if (large && id.given_lhs)
    return decline("not expanded: its residual is estimated at about %1 terms (more than --max-terms %2), and a "
                   "case split on a condition needs it whole");
  symbolic_backend backend;
  sides<symbolic_backend> s;
  try {
    s = evaluate_sides(backend, id, [](const binding& b, std::size_t) { return sym::symbolic_input(b.name, b.kind); });
  } catch (const error& e) {
    out.message = e.what();
    return out;
  }

  std::vector<sym::variable> const inputs = variables_of(id);  // the term order of every text printed
  root_set roots;
  for (const ex& f : std::set<ex, GiNaC::ex_is_less>(backend.nonnegative().begin(), backend.nonnegative().end()))
    roots.assume_nonnegative(roots(f));  // radicands, wherever defined
  std::vector<ex> numerators;    // of each non-zero real and imaginary part, roots reduced
  std::vector<ex> denominators;  // of every part, of the sides and of the condition: where one is 0, nothing is defined
  if (s.given_lhs) {  // and every divisor, though GiNaC may have cancelled it: for the case split, which reads them
    std::set<ex, GiNaC::ex_is_less> const divisors(backend.nonzero().begin(), backend.nonzero().end());
    for (const ex& d : divisors) {
      ex const n = GiNaC::numer(GiNaC::normal(roots(d)));
      if (!GiNaC::is_a<GiNaC::numeric>(n)) denominators.push_back(n);
    }
  }
  ex shown;  // the last part fraction() took, over its denominator, for the residual's text
  auto fraction = [&](const ex& e) {
    auto const [n, d] = roots.reduced_fraction(e);
    denominators.push_back(d);
    // Already expanded: printed, it is not expanded again. With roots, the part as it was, roots and all.
    shown = roots.has_roots(n) || roots.has_roots(d) ? e : n / d;
    return n;
  };
  // Without a condition, each part is first taken over a common denominator without gcds (proofs/fraction.hpp)
  // and its numerator expanded by FLINT. Where that reduces to 0, or is a polynomial, nothing else is needed; the
  // coprime numerator, which costs gcds, is computed only for the other parts.
  enum class part { vanishes, polynomial, other, too_large };
  auto examine = [&](const ex& e, ex& polynomial) {
    std::optional<common_fraction> const f = s.given_lhs ? std::nullopt : over_common_denominator(roots(e));
    if (!f) return part::other;
    polynomial_expansion const x = expand_polynomial(f->numerator, static_cast<std::size_t>(std::min(max_terms, 1e18)));
    if (x.outcome == polynomial_expansion::status::too_large) return part::too_large;
    if (x.outcome == polynomial_expansion::status::not_polynomial) {
      if (large) return part::too_large;  // GiNaC's expansion has no limit
      return roots.vanishes(f->numerator.expand()) ? part::vanishes : part::other;
    }
    if (roots.vanishes(x.value)) return part::vanishes;
    // Only a polynomial in the inputs is its own numerator: normal() may yet cancel what is inside a function
    // (cos((k^2-1)/(k-1)) - cos(k+1)), which FLINT takes as two unknowns.
    if (!f->denominator.is_equal(1) || roots.has_roots(x.value) ||
        !x.value.info(GiNaC::info_flags::rational_polynomial))
      return part::other;
    polynomial = x.value;
    return part::polynomial;
  };
  // A thousandfold over the limit is more than the estimate was seen to overshoot (73-fold, on sumsq of a product
  // with a repeated factor): not even FLINT is tried, as merely walking the residual's tree costs time and memory
  // in proportion to its size (a product of 64 quaternions: 1.1 s and 186 MiB). Sides that cancel as written
  // still do.
  if (large && size->terms > 1000 * max_terms)
    for (std::size_t k = 0; k < s.lhs.size(); ++k)
      if (!(s.lhs.elements[k].re - s.rhs.elements[k].re).is_zero() ||
          !(s.lhs.elements[k].im - s.rhs.elements[k].im).is_zero())
        return decline("not expanded: its residual is estimated at about %1 terms, over a thousand times "
                       "--max-terms %2");
  for (std::size_t k = 0; k < s.lhs.size(); ++k) {
    // Roots are replaced before anything is normal()ised: normal() rewrites the radicands inside roots.
    ex const re = s.lhs.elements[k].re - s.rhs.elements[k].re;
    ex const im = s.lhs.elements[k].im - s.rhs.elements[k].im;
    std::string const label = s.lhs.size() == 1 ? "" : "[" + std::to_string(k) + "] = ";
    // A constant part is decided by certified arithmetic (symbolic/certified.hpp), not by the methods for
    // polynomials and roots, which would take its roots for unknowns of unknown sign.
    if (sym::is_constant(re) && sym::is_constant(im)) {
      std::optional<bool> const re_zero = sym::is_zero_constant(re), im_zero = sym::is_zero_constant(im);
      if (re_zero == true && im_zero == true) continue;
      if (!re_zero || !im_zero) {
        out.outcome = proof::status::unknown;
        out.notes.push_back("whether the constant " + label + sym::print(re_zero ? im : re, sym::print_style::text, inputs) +
                      " is 0 cannot be decided (about " + sym::approximate(re_zero ? im : re) + ")");
        return out;
      }
      numerators.push_back(1);
      out.residual.push_back(label + sym::print(*re_zero ? GiNaC::I * im : re, sym::print_style::text, inputs));
      continue;
    }
    ex poly_re, poly_im;
    part const p_re = examine(re, poly_re), p_im = examine(im, poly_im);
    if (p_re == part::vanishes && p_im == part::vanishes) continue;
    if (p_re == part::too_large || p_im == part::too_large)
      return decline("not expanded past --max-terms %2 terms (its residual is estimated at about %1)");
    if (large && (p_re == part::other || p_im == part::other))
      return decline("not factored: its residual was not shown to be 0, and is estimated at about %1 terms "
                     "(more than --max-terms %2)");
    // A polynomial part is its own numerator: expanded already, with no gcd to cancel.
    auto numerator_of = [&](const ex& e, part p, const ex& polynomial) {
      if (p == part::vanishes) return ex(0);
      if (p == part::other) return fraction(e);
      shown = polynomial;
      return polynomial;
    };
    ex const n_re = numerator_of(re, p_re, poly_re);
    ex const shown_re = shown;
    ex const n_im = numerator_of(im, p_im, poly_im);
    ex const shown_im = shown;
    if (!n_re.is_zero()) numerators.push_back(n_re);
    if (!n_im.is_zero()) numerators.push_back(n_im);
    if (!n_re.is_zero() || !n_im.is_zero()) {
      std::string text = label;
      if (!n_re.is_zero()) text += sym::print_fraction(shown_re, inputs);
      if (!n_im.is_zero())
        text += (n_re.is_zero() ? "" : " + ") + std::string("i*(") + sym::print_fraction(shown_im, inputs) + ")";
      out.residual.push_back(text);
    }
  }

  std::vector<ex> conditions;  // the `given` equations, in the same roots
  if (s.given_lhs) {
    for (std::size_t k = 0; k < s.given_lhs->size(); ++k)
      for (const ex& d : {s.given_lhs->elements[k].re - s.given_rhs->elements[k].re,
                          s.given_lhs->elements[k].im - s.given_rhs->elements[k].im}) {
        // A term whose constant coefficient is exactly 0 (sqrt(3 + 2*sqrt(2)) - 1 - sqrt(2)) is no condition.
        ex const g = fraction(sym::without_zero_coefficients(d));
        if (g.is_zero()) continue;
        if (!roots.has_roots(g) && form_of(g) == sign_form::definite) {
          out.message = "the condition has no real solution: " +
                        sym::print(roots.restore(g), sym::print_style::text, inputs) + " is never 0";
          return out;
        }
        // On the reals, a sum of squares is 0 only where each square is: sumsq(U) = 0 is U0 = U1 = U2 = U3 = 0,
        // which the case split (over the complex points) would not see. As written, or once expanded.
        if (!roots.has_roots(g)) {
          std::optional<std::vector<ex>> parts = vanishing_parts(d);
          if (!parts) parts = vanishing_parts(g);
          if (parts) {
            conditions.insert(conditions.end(), parts->begin(), parts->end());
            continue;
          }
        }
        conditions.push_back(g);
      }
  }

  bool const vanishes = std::all_of(numerators.begin(), numerators.end(), [&](const ex& n) {
    return conditions.empty() ? roots.vanishes(n) : vanishes_on(n, conditions, denominators, roots);
  });
  if (vanishes) {
    out.outcome = proof::status::zero;
    out.residual.clear();
    apply_check(id, !conditions.empty(), integers_are_special(s), out);
    return out;
  }

  if (s.given_lhs) {
    // Not shown to vanish on the condition: an exact point on it where it does not is a counterexample. (With no
    // equation left, as where every coefficient of the condition is 0, any exact point is on it.)
    out.outcome = proof::status::unknown;
    // As many points as the draws give: the ones where it fails may lie on a small piece of the condition.
    std::vector<exact_sample> const on = samples_on(id, condition_equations(id), check_seed(id), 40, 40);
    for (const auto& p : on)
      if (!p.value.zero) {
        out.outcome = proof::status::nonzero;
        out.counter = counterexample_at(id, p);
        return out;
      }
    if (on.empty()) {
      // Neither a proof nor a point of evidence; but no real point found is not none there: `numeric`, as the
      // judge says (proofs/judge.hpp), with the reason, and never a pass under --strict.
      out.notes.push_back("not proved on the condition, and no real point of it was found where the identity is "
                          "defined");
      return out;
    }
    out.notes.push_back("the residual was not shown to vanish where the condition holds; it is 0 at " +
                        plural(on.size(), "exact point") + " on it");
    return out;
  }

  bool const with_roots = std::any_of(numerators.begin(), numerators.end(), [&](const ex& n) { return roots.has_roots(n); });
  out.outcome = with_roots ? proof::status::unknown : proof::status::nonzero;
  if (with_roots) out.notes.push_back("the residual has square roots whose signs did not settle whether it is 0");

  ex common = numerators[0];
  for (std::size_t k = 1; k < numerators.size(); ++k) {
    std::optional<ex> const g = polynomial_gcd(common, numerators[k]);
    common = g ? *g : GiNaC::gcd(common, numerators[k]);
  }
  for (const ex& f : candidate_factors(common, roots)) {
    // Every component's numerator is a multiple of f, so the identity holds where f = 0 and it is defined; a
    // point of that kind shows the set is not empty, nor only where the identity is undefined.
    std::vector<exact_sample> const on = samples_on(id, {f}, check_seed(id), 1, 12);
    ex const leading = sym::with_leading_plus(f, inputs);
    std::string const text = sym::print(leading, sym::print_style::text, inputs);
    std::string const math_c = sym::print(leading, sym::print_style::math_c, inputs);
    condition_factor const factor{text, GiNaC::is_a<GiNaC::add>(f) ? f.nops() : 1,
                                  recognise(id, f).value_or(math_c == text ? "" : math_c)};
    std::string const shown = factor.reading.empty() ? factor.text : factor.reading;
    if (on.empty()) {
      out.notes.push_back("not a condition, as no point of it was found where the identity is defined: " +
                          (factor.terms > 16 ? "a factor of " + std::to_string(factor.terms) + " terms" : shown) +
                          " = 0");
      continue;
    }
    if (!on[0].value.zero) {
      out.outcome = proof::status::error;
      out.message = "internal error: " + shown + " divides the residual, but at a point where it is 0 the residual is [" +
                    joined(on[0].value.difference) + "]; please report it";
      return out;
    }
    out.condition_factors.push_back(factor);
  }
  // GiNaC's factor order varies by process; the texts do not.
  std::sort(out.condition_factors.begin(), out.condition_factors.end(),
            [](const condition_factor& a, const condition_factor& b) { return a.text < b.text; });
  return out;
}

}  // namespace

proof prove(const identity& id, double max_terms) {
  try {
    return prove_unguarded(id, max_terms);
  } catch (const std::bad_alloc&) {
    throw;  // the worker reports it as the memory limit
  } catch (const std::exception& e) {
    // A step of GiNaC, CLN or FLINT that failed (prem() on a non-polynomial) proves and refutes nothing: the
    // identity is still decided by its trials and exact points, and the failed step is said.
    proof out;
    out.outcome = proof::status::unknown;
    out.notes.push_back("the symbolic proof stopped: " + message_of(e));
    return out;
  }
}

}  // namespace mathc::proofs
