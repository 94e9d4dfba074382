// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/prove/prove.hpp"

#include "core/lang/error.hpp"
#include "proofs/exact/condition.hpp"
#include "proofs/exact/counterexample.hpp"
#include "proofs/prove/degree.hpp"
#include "proofs/exact/exact_points.hpp"
#include "proofs/prove/definite.hpp"
#include "proofs/prove/fraction.hpp"
#include "proofs/prove/polynomial.hpp"
#include "proofs/prove/roots.hpp"
#include "proofs/identity/sides.hpp"
#include "proofs/prove/variety.hpp"
#include "symbolic/certified.hpp"
#include "symbolic/print.hpp"
#include "symbolic/size.hpp"
#include "symbolic/symbolic_backend.hpp"

#include <ginac/ginac.h>

#include <algorithm>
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

/// The proof's work on one identity, in stages: the sides taken symbolically; their difference reduced component by
/// component to numerators; the `given` condition in the same roots; then whether the numerators vanish (on the
/// condition), and where they do not, a counterexample or the conditions under which they do. A stage that ends
/// the proof returns false, with `out_` saying why.
class prover {
 public:
  prover(const identity& id, double max_terms) : id_(id), max_terms_(max_terms) {}

  proof run() {
    forget_factors();  // what an identity uses does not depend on those a worker decided before it
    if (!estimated() || !take_sides() || !reduce_components() || !take_condition()) return std::move(out_);
    // Only a residual that is 0 as it stands is taken to vanish without the condition: deciding it with the roots'
    // rules (roots_.vanishes) for a residual that vanishes only on the condition can cost a factorization a part.
    bool const zero = std::all_of(numerators_.begin(), numerators_.end(), [](const ex& n) { return n.is_zero(); });
    bool const vanishes = zero || std::all_of(numerators_.begin(), numerators_.end(), [&](const ex& n) {
      return conditions_.empty() ? roots_.vanishes(n) : vanishes_on(n, conditions_, denominators_, roots_);
    });
    if (vanishes) check_proof(!zero && !conditions_.empty());
    else if (sides_.given_lhs) refute_on_condition();
    else find_conditions();
    return std::move(out_);
  }

 private:
  /// Every part is expanded by FLINT, stopped past --max-terms terms: exact random points decide in microseconds
  /// what a larger expansion would take minutes or gigabytes for. The estimate bounds the expansion, often far
  /// above it where terms combine (sumsq of a product with a repeated factor: 1800 terms, estimated at 131072);
  /// where it is above --max-terms, nothing without a limit is tried (GiNaC's expansion, normal()). Only for
  /// rational residuals, where the estimate is a product of sums.
  bool estimated() {
    size_ = estimate_size(id_);
    large_ = size_ && size_->degree && size_->terms > max_terms_;
    if (large_ && id_.given_lhs) return decline(step::declined::reason::case_split);
    return true;
  }

  bool decline(step::declined::reason why) {
    out_.outcome = proof::status::declined;
    out_.steps.push_back(step::declined{why, size_ ? std::optional<double>(size_->terms) : std::nullopt, max_terms_});
    return false;
  }

  bool fail(failure::kind what, std::string detail, std::vector<std::string> values = {}) {
    out_.outcome = proof::status::error;
    out_.failure = failure{what, std::move(detail), std::move(values)};
    return false;
  }

  /// The sides over symbolic inputs; every radicand is non-negative wherever they are defined, and every divisor
  /// non-zero, though GiNaC may have cancelled it: the case split reads them.
  bool take_sides() {
    try {
      sides_ = evaluate_sides(backend_, id_, [](const binding& b, std::size_t) { return sym::symbolic_input(b.name, b.kind); });
    } catch (const error& e) {
      return fail(failure::kind::evaluation, e.what());
    }
    inputs_ = variables_of(id_);
    for (const ex& f : std::set<ex, GiNaC::ex_is_less>(backend_.nonnegative().begin(), backend_.nonnegative().end()))
      roots_.assume_nonnegative(roots_(f));
    if (sides_.given_lhs) {
      std::set<ex, GiNaC::ex_is_less> const divisors(backend_.nonzero().begin(), backend_.nonzero().end());
      for (const ex& d : divisors) {
        ex const n = GiNaC::numer(GiNaC::normal(roots_(d)));
        if (!GiNaC::is_a<GiNaC::numeric>(n)) denominators_.push_back(n);
      }
    }
    return true;
  }

  /// The numerator of `e`, roots reduced; its denominator is kept, and `shown_` is the part for the residual's
  /// text: already expanded, it is not expanded again when printed; with roots, as it was, roots and all.
  ex fraction(const ex& e) {
    auto const [n, d] = roots_.reduced_fraction(e);
    denominators_.push_back(d);
    shown_ = roots_.has_roots(n) || roots_.has_roots(d) ? e : n / d;
    return n;
  }

  enum class part { vanishes, polynomial, other, too_large };

  /// Without a condition, a part is first taken over a common denominator without gcds (proofs/prove/fraction.hpp) and
  /// its numerator expanded by FLINT. Where that reduces to 0, or is a polynomial (`polynomial`), nothing else is
  /// needed; the coprime numerator, which costs gcds, is computed only for the other parts.
  part examine(const ex& e, ex& polynomial) {
    std::optional<common_fraction> const f = sides_.given_lhs ? std::nullopt : over_common_denominator(roots_(e));
    if (!f) return part::other;
    polynomial_expansion const x = expand_polynomial(f->numerator, static_cast<std::size_t>(std::min(max_terms_, 1e18)));
    if (x.outcome == polynomial_expansion::status::too_large) return part::too_large;
    if (x.outcome == polynomial_expansion::status::not_polynomial) {
      if (large_) return part::too_large;  // GiNaC's expansion has no limit
      return roots_.vanishes(f->numerator.expand()) ? part::vanishes : part::other;
    }
    if (roots_.vanishes(x.value)) return part::vanishes;
    // Only a polynomial in the inputs is its own numerator: normal() may yet cancel what is inside a function
    // (cos((k^2-1)/(k-1)) - cos(k+1)), which FLINT takes as two unknowns.
    if (!f->denominator.is_equal(1) || roots_.has_roots(x.value) || !x.value.info(GiNaC::info_flags::rational_polynomial))
      return part::other;
    polynomial = x.value;
    return part::polynomial;
  }

  /// The numerator of a part `examine` found to be `p`.
  ex numerator_of(const ex& e, part p, const ex& polynomial) {
    if (p == part::vanishes) return 0;
    if (p == part::other) return fraction(e);
    shown_ = polynomial;  // a polynomial part is its own numerator: expanded already, with no gcd to cancel
    return polynomial;
  }

  /// A residual part as a person reads it: over one denominator, which print_fraction finds by GiNaC's normal().
  /// That has no limit, and with roots in a large part it took as long as the proof (57,548 nodes with nested
  /// unitV: 12 s of 25 s, tests/fuzz/engine-findings/case_split_factor_slow), so a large part is printed as it
  /// stands.
  std::string residual_text(const ex& shown) const {
    constexpr std::size_t largest_normalized = 5000;  // nodes
    if (sym::nodes_up_to(shown, largest_normalized) <= largest_normalized) return sym::print_fraction(shown, inputs_);
    return sym::print(shown, sym::print_style::text, inputs_);
  }

  /// A constant part, decided by certified arithmetic (symbolic/certified.hpp), not by the methods for polynomials
  /// and roots, which would take its roots for unknowns of unknown sign. False when that is undecided.
  bool take_constant(std::size_t k, const ex& re, const ex& im, const std::string& label) {
    std::optional<bool> const re_zero = sym::is_zero_constant(re), im_zero = sym::is_zero_constant(im);
    if (re_zero == true && im_zero == true) return true;
    if (!re_zero || !im_zero) {
      out_.outcome = proof::status::unknown;
      ex const undecided = re_zero ? im : re;
      out_.steps.push_back(step::undecided_constant{sides_.lhs.size() == 1 ? std::nullopt : std::optional(k),
                                                    sym::print(undecided, sym::print_style::text, inputs_),
                                                    sym::approximate(undecided)});
      return false;
    }
    numerators_.push_back(1);
    out_.residual.push_back(label + sym::print(*re_zero ? GiNaC::I * im : re, sym::print_style::text, inputs_));
    return true;
  }

  /// Each component of LHS - RHS as numerators, its residual's text where it is not 0. Roots are replaced before
  /// anything is normal()ised: normal() rewrites the radicands inside roots.
  bool reduce_components() {
    // A thousandfold over the limit is more than the estimate was seen to overshoot (73-fold, on sumsq of a product
    // with a repeated factor): not even FLINT is tried, as merely walking the residual's tree costs time and memory
    // in proportion to its size (a product of 64 quaternions: 1.1 s and 186 MiB). Sides that cancel as written
    // still do.
    bool const far_too_large = large_ && size_->terms > 1000 * max_terms_;
    for (std::size_t k = 0; k < sides_.lhs.size(); ++k) {
      ex const re = sides_.lhs.elements[k].re - sides_.rhs.elements[k].re;
      ex const im = sides_.lhs.elements[k].im - sides_.rhs.elements[k].im;
      if (far_too_large && !(re.is_zero() && im.is_zero())) return decline(step::declined::reason::far_too_large);
    }
    for (std::size_t k = 0; k < sides_.lhs.size(); ++k) {
      ex const re = sides_.lhs.elements[k].re - sides_.rhs.elements[k].re;
      ex const im = sides_.lhs.elements[k].im - sides_.rhs.elements[k].im;
      std::string const label = sides_.lhs.size() == 1 ? "" : "[" + std::to_string(k) + "] = ";
      if (sym::is_constant(re) && sym::is_constant(im)) {
        if (!take_constant(k, re, im, label)) return false;
        continue;
      }
      ex poly_re, poly_im;
      part const p_re = examine(re, poly_re), p_im = examine(im, poly_im);
      if (p_re == part::vanishes && p_im == part::vanishes) continue;
      if (p_re == part::too_large || p_im == part::too_large) return decline(step::declined::reason::too_large);
      if (large_ && (p_re == part::other || p_im == part::other)) return decline(step::declined::reason::not_factored);
      ex const n_re = numerator_of(re, p_re, poly_re);
      ex const shown_re = shown_;
      ex const n_im = numerator_of(im, p_im, poly_im);
      if (!n_re.is_zero()) numerators_.push_back(n_re);
      if (!n_im.is_zero()) numerators_.push_back(n_im);
      if (n_re.is_zero() && n_im.is_zero()) continue;
      std::string text = label;
      if (!n_re.is_zero()) text += residual_text(shown_re);
      if (!n_im.is_zero()) text += (n_re.is_zero() ? "" : " + ") + std::string("i*(") + residual_text(shown_) + ")";
      out_.residual.push_back(text);
    }
    return true;
  }

  /// The `given` equations, in the same roots. False for a condition shown to have no real point.
  bool take_condition() {
    if (!sides_.given_lhs) return true;
    out_.how = method::case_split;
    for (std::size_t k = 0; k < sides_.given_lhs->size(); ++k)
      for (const ex& d : {sides_.given_lhs->elements[k].re - sides_.given_rhs->elements[k].re,
                          sides_.given_lhs->elements[k].im - sides_.given_rhs->elements[k].im}) {
        // A term whose constant coefficient is exactly 0 (sqrt(3 + 2*sqrt(2)) - 1 - sqrt(2)) is no condition.
        ex const g = fraction(sym::without_zero_coefficients(d));
        if (g.is_zero()) continue;
        if (!roots_.has_roots(g) && form_of(g) == sign_form::definite)
          return fail(failure::kind::condition_without_real_points,
                      sym::print(roots_.restore(g), sym::print_style::text, inputs_));
        // On the reals, a sum of squares is 0 only where each square is: sumsq(U) = 0 is U0 = U1 = U2 = U3 = 0,
        // which the case split (over the complex points) would not see. As written, or once expanded.
        std::optional<std::vector<ex>> parts;
        if (!roots_.has_roots(g)) {
          parts = vanishing_parts(d);
          if (!parts) parts = vanishing_parts(g);
        }
        if (parts) conditions_.insert(conditions_.end(), parts->begin(), parts->end());
        else conditions_.push_back(g);
      }
    return true;
  }

  /// The second check applied to a proof: an unsound step is an error; a `given` without a real point where the
  /// identity is defined proves nothing. A residual that is 0 without the condition is checked at points anywhere
  /// (`on_condition` false), as the proof did not use the condition: exact points on one can cost seconds
  /// to find and certify (cinv(cinv(V)) == cos(cinv(U)), whose solutions are cosines of algebraic numbers).
  void check_proof(bool on_condition) {
    out_.outcome = proof::status::zero;
    out_.residual.clear();
    exact_check const c = check_exactly(id_, on_condition, integers_are_special(sides_));
    if (c.counter) {
      out_.counter = c.counter;
      fail(failure::kind::unsound_proof, "");
    } else if (c.points == 0 && on_condition) {
      // Not found is not none: a condition is said to have no real point only where that is shown (definite).
      out_.outcome = proof::status::unknown;
      out_.steps.push_back(step::unchecked{});
    } else if (c.points == 0) {
      // Defined at no exact point (k/(cos(k)^2 + sin(k)^2 - 1)): what trials in doubles see there is rounding.
      fail(failure::kind::undefined_at_exact_points, "");
    } else {
      out_.steps.push_back(step::checked{c.points, on_condition});
    }
  }

  /// Not shown to vanish on the condition: an exact point on it where it does not is a counterexample. (With no
  /// equation left, as where every coefficient of the condition is 0, any exact point is on it.) As many points as
  /// the draws give: the ones where it fails may lie on a small piece of the condition.
  void refute_on_condition() {
    out_.outcome = proof::status::unknown;
    std::vector<exact_sample> const on = samples_on(id_, condition_equations(id_), check_seed(id_), 40, 40);
    for (const auto& p : on)
      if (!p.value.zero) {
        out_.outcome = proof::status::nonzero;
        out_.counter = counterexample_at(id_, p);
        return;
      }
    // No point found is not none: `numeric`, as the judge says (proofs/judge/judge.hpp), never a pass under --strict.
    out_.steps.push_back(step::not_shown_on_condition{on.size()});
  }

  /// The residual's factors common to every component where the identity holds, each with an exact point where it
  /// is 0 and the identity is defined: such a point shows the set is not empty, nor only where it is undefined.
  void find_conditions() {
    bool const with_roots = std::any_of(numerators_.begin(), numerators_.end(), [&](const ex& n) { return roots_.has_roots(n); });
    out_.outcome = with_roots ? proof::status::unknown : proof::status::nonzero;
    if (with_roots) out_.steps.push_back(step::unsettled_roots{});
    ex common = numerators_[0];
    for (std::size_t k = 1; k < numerators_.size(); ++k) {
      std::optional<ex> const g = polynomial_gcd(common, numerators_[k]);
      common = g ? *g : GiNaC::gcd(common, numerators_[k]);
    }
    for (const ex& f : candidate_factors(common, roots_)) {
      std::vector<exact_sample> const on = samples_on(id_, {f}, check_seed(id_), 1, 12);
      ex const leading = sym::with_leading_plus(f, inputs_);
      std::string const text = sym::print(leading, sym::print_style::text, inputs_);
      std::string const math_c = sym::print(leading, sym::print_style::math_c, inputs_);
      condition_factor const factor{text, GiNaC::is_a<GiNaC::add>(f) ? f.nops() : 1,
                                    recognise(id_, f).value_or(math_c == text ? "" : math_c)};
      if (on.empty()) {
        out_.steps.push_back(step::rejected_factor{factor});
      } else if (!on[0].value.zero) {
        fail(failure::kind::unsound_factor, factor.reading.empty() ? factor.text : factor.reading, on[0].value.difference);
        return;
      } else {
        out_.condition_factors.push_back(factor);
      }
    }
    // GiNaC's factor order varies by process; the texts do not.
    std::sort(out_.condition_factors.begin(), out_.condition_factors.end(),
              [](const condition_factor& a, const condition_factor& b) { return a.text < b.text; });
  }

  const identity& id_;
  double const max_terms_;
  std::optional<size_estimate> size_;
  bool large_ = false;  ///< estimated above --max-terms
  symbolic_backend backend_;
  sides<symbolic_backend> sides_;
  std::vector<sym::variable> inputs_;  // the term order of every text printed
  root_set roots_;
  std::vector<ex> numerators_;    // of each non-zero real and imaginary part, roots reduced
  std::vector<ex> denominators_;  // of every part, the sides' divisors and the condition: where one is 0, nothing
                                  // is defined
  std::vector<ex> conditions_;    // the `given` equations, in the same roots
  ex shown_;  // the last part fraction() or numerator_of() took, for the residual's text
  proof out_;
};

}  // namespace

std::optional<std::string> proof::condition() const {
  if (condition_factors.empty()) return std::nullopt;
  std::string text;
  for (const auto& f : condition_factors)
    text += (text.empty() ? "" : " * ") + (condition_factors.size() > 1 && f.terms > 1 ? "(" + f.text + ")" : f.text);
  return text;
}

proof prove(const identity& id, double max_terms) {
  try {
    return prover(id, max_terms).run();
  } catch (const std::bad_alloc&) {
    throw;  // the worker reports it as the memory limit
  } catch (const std::exception& e) {
    // A step of GiNaC, CLN or FLINT that failed (prem() on a non-polynomial) proves and refutes nothing: the
    // identity is still decided by its trials and exact points, and the failed step is said.
    proof out;
    out.outcome = proof::status::unknown;
    out.steps.push_back(step::proof_stopped{message_of(e)});
    return out;
  }
}

}  // namespace mathc::proofs
