// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/prove/roots.hpp: square roots in a symbolic residual, made polynomial. Each b^(k/2) becomes t^k for a new symbol
// t with t^2 = b; powers t^2 are then reduced by pseudo-division, so a root cannot hide a 0. In Math-c a real root
// is the principal root of a non-negative radicand (a negative one is a domain error), so t >= 0, and that sign is
// what decides identities such as sqrt(f*g) == sqrt(f)*sqrt(g): a*t + b = 0 follows from a^2*t^2 = b^2 when a*t and
// -b are provably of one sign. Method and limits: docs/verdicts.md, "Roots".
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace mathc::proofs {

class root_set : public GiNaC::map_function {
 public:
  struct root {
    GiNaC::symbol t;
    GiNaC::ex radicand;  ///< a rational function of the inputs and of earlier roots
  };

  /// `e` with each b^(k/2) replaced by t^k, innermost roots first, reusing a root whose radicand is b (or 1/b).
  GiNaC::ex operator()(const GiNaC::ex& e) override;

  /// `n` with every t^2 replaced by its radicand: pseudo-remainders by q*t^2 - p, outermost root first. It is 0
  /// exactly where n is, wherever the radicands' denominators q are not 0 (where the roots are defined).
  GiNaC::ex reduce(GiNaC::ex n) const;

  /// The numerator of `e` with its roots replaced and reduced: it vanishes where e does, where e is defined.
  GiNaC::ex reduced_numerator(const GiNaC::ex& e) { return reduced_fraction(e).first; }
  /// That numerator and the denominator it is over (roots replaced, not reduced): where the denominator is 0, e is
  /// not defined.
  std::pair<GiNaC::ex, GiNaC::ex> reduced_fraction(const GiNaC::ex& e);

  /// Whether the polynomial `n` (in the inputs and the roots) is 0 at every point where the roots are defined:
  /// it reduces to 0, or a factor a*t + b of it does by the sign rule above.
  bool vanishes(const GiNaC::ex& n) const { return vanishes(n, roots_.size() + 1); }

  /// Whether `e` is >= 0 at every real point where the roots are defined: each term of it (or of each factor of
  /// it, or each factor taken to an even power) is a positive number times even powers of inputs and any powers
  /// of roots.
  bool nonnegative(const GiNaC::ex& e) const;

  /// A polynomial free of roots that vanishes wherever `h` does: for h = a*t + b, t the outermost root, the square
  /// a^2*p - b^2*q (t^2 = p/q), and so on until no root is left. Its zeros may be more than h's (where a*t = b);
  /// nullopt when h is not linear in its outermost root.
  std::optional<GiNaC::ex> without_roots(GiNaC::ex h) const;

  /// A polynomial free of roots that vanishes exactly where `h` does, where the roots are defined: for
  /// h = a*t + b with a*t and -b provably of one sign, a^2*p - b^2*q (t^2 = p/q), as sqrt(s) - 1 is 0 exactly
  /// where s - 1 is. Nullopt when h is not of that form, or an inner root is left.
  std::optional<GiNaC::ex> equivalent_polynomial(const GiNaC::ex& h) const;

  /// Notes that `e` (in the inputs and the roots) is >= 0 wherever the roots are defined: a radicand the
  /// evaluation took the root of, though the root itself may have gone (sqrt(k)*sqrt(k) is k).
  void assume_nonnegative(const GiNaC::ex& e) { nonnegative_.push_back(e.expand()); }

  /// The outermost root of `h` when `h` is linear in it, nullopt otherwise.
  std::optional<GiNaC::ex> linear_root(const GiNaC::ex& h) const;

  /// The same set with `x` replaced by `value` in every radicand; nullopt when `value` has a root in it and a
  /// radicand has x: a radicand would then hold roots of its own, and t^2 = radicand would no longer say what t is.
  std::optional<root_set> substituted(const GiNaC::ex& x, const GiNaC::ex& value) const;

  /// The roots put back, for display: t becomes sqrt(radicand).
  GiNaC::ex restore(GiNaC::ex e) const;

  bool has_roots(const GiNaC::ex& e) const;
  bool is_root(const GiNaC::ex& e) const;
  const std::vector<root>& roots() const { return roots_; }

 private:
  GiNaC::ex root_of(const GiNaC::ex& base);
  bool vanishes(const GiNaC::ex& n, std::size_t depth) const;
  bool factor_vanishes(const GiNaC::ex& h, std::size_t depth) const;
  bool nonnegative_terms(const GiNaC::ex& e) const;

  bool known_nonnegative(const GiNaC::ex& f) const;
  /// The outermost root of `h` when `h` is linear in it, else null.
  const root* outermost_linear(const GiNaC::ex& h) const;
  /// For h = a*t + b (t = outermost_linear(h)) with a*t and -b provably of one sign, a^2*p - b^2*q (t^2 = p/q),
  /// which is 0 exactly where h is; nullopt otherwise.
  std::optional<GiNaC::ex> squared_of_one_sign(const GiNaC::ex& h) const;

  std::vector<root> roots_;
  std::vector<GiNaC::ex> nonnegative_;  ///< assume_nonnegative()'s, expanded
  std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less> replaced_;  ///< operator()'s answers, by node
};

}  // namespace mathc::proofs
