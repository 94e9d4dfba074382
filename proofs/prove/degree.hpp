// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/prove/degree.hpp: a bound on the degree of LHS - RHS, for the Schwartz-Zippel bound of exact random
// evaluation: a non-zero polynomial of degree d vanishes at a uniform random point of S^n with probability at
// most d/|S|. The bound is computed by the language's own evaluator over a third backend, whose element is a
// degree: so user functions, rebindings, indexing and every built-in are read as the other two backends read
// them.
#pragma once

#include "core/lang/ast.hpp"
#include "core/lang/builtins.hpp"
#include "core/lang/mode.hpp"
#include "core/lang/value.hpp"
#include "proofs/identity/suite.hpp"

#include <ginac/ginac.h>

#include <array>
#include <complex>
#include <concepts>
#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace mathc::proofs {

/// An element as a rational function of the input components, by degrees only: a numerator of degree at most
/// `numerator` over the product of the denominator's factors (each a real polynomial, by its id) with their
/// multiplicities. Two elements that share a factor share its id, so that summing them costs no degree.
struct degree {
  bool rational = true;   ///< false: not a rational function of the inputs (a root, a cosine): no bound
  std::size_t numerator = 0;
  std::map<std::size_t, std::size_t> denominator;  ///< factor id -> multiplicity
  std::optional<GiNaC::numeric> value;             ///< a constant's exact (complex) rational value, where known
  /// About how many terms the numerator has once expanded: an estimate for choosing a method, not a bound any
  /// verdict rests on (a sum adds them, a product multiplies them).
  double terms = 1;
  std::size_t id = 0;                              ///< this element, through copies: its reciprocal's factor is one

  bool constant() const { return rational && numerator == 0 && denominator.empty(); }
};

/// The evaluator's backend of degrees (the concept lang::backend). Every quotient is bounded as a complex one,
/// q*conj(p)/|p|^2, so that denominators stay real.
class degree_backend {
 public:
  using element = degree;
  using value = lang::basic_value<element>;
  using quat4 = std::array<element, 4>;

  degree_backend();

  /// An input component: degree 1.
  element input() const;
  /// The degree of a denominator factor.
  std::size_t factor_degree(std::size_t factor) const;
  /// The degree of the denominator of `e`.
  std::size_t denominator_degree(const element& e) const;

  element constant(std::complex<double> c) const;
  element literal(const lang::number& n) const;
  element pi() const;
  std::optional<double> as_integer(const element& e) const;

  element add(const element& a, const element& b) const;
  element subtract(const element& a, const element& b) const;
  element multiply(const element& a, const element& b) const;
  element divide(const element& a, const element& b) const;
  element power(const element& a, const element& b, bool complex) const;
  element negate(const element& a) const;

  quat4 hamilton(const quat4& a, const quat4& b, bool complex, quat_mode mode) const;
  quat4 cb(const quat4& a, const quat4& b, bool complex, quat_mode mode) const;
  quat4 conj(const quat4& a, bool complex) const;

  // The built-ins by their table entries' degree rules (core/lang/builtins.hpp): a member of each one's name,
  // as lang::backend asks, made from the list, all of them by_rule(): no case per built-in.
#define MATHC_BUILTIN(id, ...) \
  template <class... Args>     \
  auto id(const Args&... args) const { return by_rule<lang::builtin::id>(args...); }
#include "core/lang/builtins.inc"
#undef MATHC_BUILTIN

 private:
  /// The built-in `F` of the arguments lang::computes gives it: values (a matrix mapping), or elements or a
  /// quaternion followed by the kind (and the mode, which no degree depends on).
  template <lang::builtin F, class... Args>
  auto by_rule(const Args&... args) const {
    if constexpr ((std::same_as<Args, value> && ...)) {
      std::vector<element> out = matrix_rule(F, {args...});
      if constexpr (lang::takes(F, lang::mapping::square_to_square)) return out;
      else return out[0];
    } else {
      std::vector<element> elements;
      bool complex = false;
      (gather(elements, complex, args), ...);
      if constexpr ((std::same_as<Args, quat4> || ...)) return quaternion_rule(F, elements, complex);
      else return elements_rule(F, elements, complex);
    }
  }
  static void gather(std::vector<element>& out, bool&, const element& x) { out.push_back(x); }
  static void gather(std::vector<element>& out, bool&, const quat4& q) { out.insert(out.end(), q.begin(), q.end()); }
  static void gather(std::vector<element>&, bool& complex, bool kind) { complex = kind; }
  static void gather(std::vector<element>&, bool&, quat_mode) {}

  element elements_rule(lang::builtin f, std::span<const element> args, bool complex) const;
  quat4 quaternion_rule(lang::builtin f, std::span<const element> components, bool complex) const;
  std::vector<element> matrix_rule(lang::builtin f, const std::vector<value>& args) const;

  struct state {
    std::vector<std::size_t> factor_degrees;
    std::map<std::size_t, std::size_t> reciprocals;  ///< element id -> the factor of its |.|^2
    std::size_t next_id = 1;
  };

  element fresh(element e) const;
  element unbounded(double terms) const;
  element reciprocal(const element& a) const;
  std::size_t new_factor(std::size_t degree) const;
  /// Every pairwise product summed: a bound for any bilinear form of `a` and `b`.
  quat4 bilinear(const quat4& a, const quat4& b) const;
  /// `count` results of the rule `rule` applied to `args`, all over one new denominator.
  std::vector<element> apply(const std::optional<lang::degree_rule>& rule, std::span<const element> args,
                             std::size_t count) const;

  std::shared_ptr<state> state_;
};

/// What expanding LHS - RHS would cost, read off the identity by the degree backend.
struct size_estimate {
  /// The degree of the numerator, over all input components, of the component of LHS - RHS of the highest one;
  /// nullopt where the identity is not rational (sqrt, unitV, heronf, abs, cos, sin, a matrix inverse, a power
  /// with an exponent that is not a constant integer), where no such bound holds.
  std::optional<std::size_t> degree;
  double terms = 0;  ///< about how many terms the largest component's numerator has, expanded
};

/// The size of `id`'s residual; nullopt where the degree backend cannot evaluate it.
std::optional<size_estimate> estimate_size(const identity& id);

/// estimate_size(id)->degree: the Schwartz-Zippel degree.
std::optional<std::size_t> numerator_degree_bound(const identity& id);

}  // namespace mathc::proofs
