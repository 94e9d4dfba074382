// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/prove/degree.hpp"

#include "core/lang/backend.hpp"
#include "core/lang/error.hpp"
#include "proofs/identity/sides.hpp"
#include "symbolic/format.hpp"
#include "symbolic/symbolic_backend.hpp"

#include <algorithm>
#include <cmath>

namespace mathc::proofs {
namespace {

/// No exponent is expanded beyond this: past it the bound is no use, and the products would overflow.
constexpr double max_exponent = 1e6;

/// A constant's value is kept only while its numerator and denominator have at most this many bits: past it,
/// the value is unknown, which costs a bound (an exponent) and never gives a wrong one.
constexpr long max_value_bits = 4096;

std::optional<GiNaC::numeric> bounded(const GiNaC::numeric& v) {
  GiNaC::numeric const re = v.real(), im = v.imag();
  for (const GiNaC::numeric& part : {re, im})
    if (part.numer().int_length() > max_value_bits || part.denom().int_length() > max_value_bits) return std::nullopt;
  return v;
}

/// Term counts past this are all "too many": the estimate stays finite.
double capped(double terms) { return std::min(terms, 1e300); }

double total_terms(std::span<const degree> args) {
  double t = 0;
  for (const auto& e : args) t = capped(t + e.terms);
  return t;
}

bool any_unbounded(std::span<const degree> args) {
  return std::any_of(args.begin(), args.end(), [](const degree& e) { return !e.rational; });
}

bool all_constant(std::span<const degree> args) {
  return std::all_of(args.begin(), args.end(), [](const degree& e) { return e.constant(); });
}

/// The degree rule of `f` called as `wanted` says (the first overload whose mapping it is).
std::optional<lang::degree_rule> rule_of(lang::builtin f, bool complex, bool (*wanted)(lang::mapping)) {
  for (const auto& o : lang::info_of(f).overloads)
    if (wanted(o.mapping)) return complex && o.complex_degree ? o.complex_degree : o.degree;
  return std::nullopt;
}

}  // namespace

degree_backend::degree_backend() : state_(std::make_shared<state>()) {}

degree degree_backend::fresh(degree e) const {
  e.id = state_->next_id++;
  return e;
}

degree degree_backend::unbounded(double terms) const {
  degree e;
  e.rational = false;
  e.terms = terms;
  return fresh(e);
}

std::size_t degree_backend::new_factor(std::size_t d) const {
  state_->factor_degrees.push_back(d);
  return state_->factor_degrees.size() - 1;
}

std::size_t degree_backend::factor_degree(std::size_t factor) const { return state_->factor_degrees.at(factor); }

std::size_t degree_backend::denominator_degree(const degree& e) const {
  std::size_t d = 0;
  for (auto [factor, power] : e.denominator) d += power * factor_degree(factor);
  return d;
}

degree degree_backend::input() const {
  degree e;
  e.numerator = 1;
  return fresh(e);
}

// A literal's value is the exact rational the symbolic backend reads it as: (1e16+1) - 1e16 is 1, not 0.
degree degree_backend::constant(std::complex<double> c) const {
  degree e;
  e.value = sym::decimal_value(c.real()) + GiNaC::I * sym::decimal_value(c.imag());
  return fresh(e);
}

degree degree_backend::literal(const lang::number& n) const {
  degree e;
  GiNaC::numeric const v = sym::literal_value(n);
  e.value = n.imaginary ? GiNaC::numeric(0, 1) * v : v;
  return fresh(e);
}

degree degree_backend::pi() const { return fresh(degree{}); }  // a constant, of no rational value

std::optional<double> degree_backend::as_integer(const degree& e) const {
  if (!e.constant()) return std::nullopt;
  if (!e.value) throw error("a constant whose exact value the degree bound does not follow");
  if (!e.value->is_integer()) throw error(sym::format_number(*e.value) + " is not an integer");
  return e.value->to_double();
}

// p/P + q/Q over the least common multiple L of P and Q: (p*(L/P) + q*(L/Q))/L.
degree degree_backend::add(const degree& a, const degree& b) const {
  if (!a.rational || !b.rational) return unbounded(capped(a.terms + b.terms));
  degree out;
  out.denominator = a.denominator;
  for (auto [factor, power] : b.denominator) out.denominator[factor] = std::max(out.denominator[factor], power);
  std::size_t const l = denominator_degree(out);
  out.numerator = std::max(a.numerator + l - denominator_degree(a), b.numerator + l - denominator_degree(b));
  if (a.value && b.value) out.value = bounded(*a.value + *b.value);
  out.terms = a.constant() ? b.terms : b.constant() ? a.terms : capped(a.terms + b.terms);
  return fresh(out);
}

degree degree_backend::subtract(const degree& a, const degree& b) const { return add(a, negate(b)); }

degree degree_backend::negate(const degree& a) const {
  degree out = a;
  if (out.value) out.value = -*out.value;
  return fresh(out);
}

degree degree_backend::multiply(const degree& a, const degree& b) const {
  if (!a.rational || !b.rational) return unbounded(capped(a.terms * b.terms));
  degree out;
  out.numerator = a.numerator + b.numerator;
  out.denominator = a.denominator;
  for (auto [factor, power] : b.denominator) out.denominator[factor] += power;
  if (a.value && b.value) out.value = bounded(*a.value * *b.value);
  out.terms = capped(a.terms * b.terms);
  return fresh(out);
}

// 1/(p/P) = P*conj(p)/|p|^2: the numerator gains the degree of P, |p|^2 is one new real factor of twice p's.
// The same element divided by twice has the same reciprocal, so `U/k + V/k` costs one denominator.
degree degree_backend::reciprocal(const degree& a) const {
  if (!a.rational) return unbounded(a.terms);
  if (a.constant()) {
    degree out;
    if (a.value && !a.value->is_zero()) out.value = a.value->inverse();
    return fresh(out);
  }
  auto [it, added] = state_->reciprocals.try_emplace(a.id, 0);
  if (added) it->second = new_factor(2 * a.numerator);
  degree out;
  out.numerator = denominator_degree(a) + a.numerator;
  out.denominator[it->second] = 1;
  out.terms = a.terms;
  return fresh(out);
}

degree degree_backend::divide(const degree& a, const degree& b) const { return multiply(a, reciprocal(b)); }

degree degree_backend::power(const degree& a, const degree& b, bool) const {
  if (!a.rational || !b.rational) return unbounded(capped(a.terms * b.terms));
  if (a.constant() && b.constant()) {
    degree out;
    if (a.value && b.value && b.value->is_integer() && GiNaC::abs(*b.value) <= max_value_bits &&
        !(a.value->is_zero() && b.value->is_negative()))
      out.value = bounded(a.value->power(*b.value));
    return fresh(out);
  }
  // Only an exponent known exactly to be an integer bounds the degree: with e = (1e16+1) - 1e16, k^e is k.
  if (!b.constant() || !b.value || !b.value->is_integer() || GiNaC::abs(*b.value) > max_exponent)
    return unbounded(capped(a.terms * b.terms));  // k^y, k^0.5: not rational in the inputs
  double const k = b.value->to_double();
  auto const n = static_cast<std::size_t>(std::abs(k));
  degree out;
  out.numerator = a.numerator * n;
  out.terms = capped(std::pow(a.terms, static_cast<double>(n)));
  for (auto [factor, power] : a.denominator) out.denominator[factor] = power * n;
  out = fresh(out);
  return k < 0 ? reciprocal(out) : out;
}

degree_backend::quat4 degree_backend::bilinear(const quat4& a, const quat4& b) const {
  degree sum = constant(0);
  double most_a = 0, most_b = 0;
  for (const auto& x : a) {
    most_a = std::max(most_a, x.terms);
    for (const auto& y : b) sum = add(sum, multiply(x, y));
  }
  for (const auto& y : b) most_b = std::max(most_b, y.terms);
  sum.value.reset();
  sum.terms = capped(4 * most_a * most_b);  // each component of a product of quaternions sums four products
  return {sum, fresh(sum), fresh(sum), fresh(sum)};
}

degree_backend::quat4 degree_backend::hamilton(const quat4& a, const quat4& b, bool, quat_mode) const {
  return bilinear(a, b);
}

degree_backend::quat4 degree_backend::cb(const quat4& a, const quat4& b, bool, quat_mode) const {
  return bilinear(a, b);
}

degree_backend::quat4 degree_backend::conj(const quat4& a, bool) const {
  return {fresh(a[0]), negate(a[1]), negate(a[2]), negate(a[3])};  // U° = [U0 -U1 -U2 -U3]
}

// Each result P(x)/Q(x), P of degree a and Q of degree b in the arguments x_i = n_i/L over their least common
// denominator L, with M the larger of deg L and the highest deg n_i: P(x) = P'(n)/L^a, Q(x) = Q'(n)/L^b with
// deg P' <= a*M and deg Q' <= b*M, so P/Q = P'*L^(b-a)/Q' (or P'/(Q'*L^(a-b))), Q' one new factor.
std::vector<degree> degree_backend::apply(const std::optional<lang::degree_rule>& rule, std::span<const degree> args,
                                          std::size_t count) const {
  std::vector<degree> out;
  if (all_constant(args)) {
    for (std::size_t k = 0; k < count; ++k) out.push_back(fresh(degree{}));
    return out;
  }
  double const t = total_terms(args);
  if (!rule || any_unbounded(args)) {
    for (std::size_t k = 0; k < count; ++k) out.push_back(unbounded(t));
    return out;
  }
  degree common = constant(0);  // the sum of the arguments: its denominator is L, its numerator max deg n_i
  for (const auto& x : args) common = add(common, x);
  std::size_t const l = denominator_degree(common);
  std::size_t const m = std::max(common.numerator, l);
  degree result;
  result.numerator = rule->numerator * m + (rule->denominator > rule->numerator ? (rule->denominator - rule->numerator) * l : 0);
  if (rule->numerator > rule->denominator)
    for (auto [factor, power] : common.denominator) result.denominator[factor] = power * (rule->numerator - rule->denominator);
  if (rule->denominator > 0) result.denominator[new_factor(rule->denominator * m)] = 1;
  result.terms = capped(std::pow(t, static_cast<double>(std::max<std::size_t>(rule->numerator, 1))));
  for (std::size_t k = 0; k < count; ++k) out.push_back(fresh(result));
  return out;
}

degree degree_backend::elements_rule(lang::builtin f, std::span<const degree> args, bool complex) const {
  auto const rule = rule_of(f, complex, [](lang::mapping m) { return m == lang::mapping::each || m == lang::mapping::scalars; });
  return apply(rule, args, 1)[0];
}

degree_backend::quat4 degree_backend::quaternion_rule(lang::builtin f, std::span<const degree> a,
                                                      bool complex) const {
  auto const rule = rule_of(f, complex, [](lang::mapping m) { return m == lang::mapping::quaternion; });
  std::vector<degree> const out = apply(rule, a, 4);
  return {out[0], out[1], out[2], out[3]};
}

std::vector<degree> degree_backend::matrix_rule(lang::builtin f, const std::vector<value>& args) const {
  bool complex = false;
  std::vector<degree> all;
  for (const auto& v : args) {
    complex = complex || v.complex;
    all.insert(all.end(), v.elements.begin(), v.elements.end());
  }
  auto const rule = rule_of(f, complex, [](lang::mapping m) {
    return m == lang::mapping::square_to_scalar || m == lang::mapping::square_to_square ||
           m == lang::mapping::elements_to_scalar || m == lang::mapping::vectors_to_scalar;
  });
  bool const square = std::any_of(lang::info_of(f).overloads.begin(), lang::info_of(f).overloads.end(),
                                  [](const lang::overload& o) { return o.mapping == lang::mapping::square_to_square; });
  return apply(rule, all, square ? args[0].size() : 1);
}

std::optional<size_estimate> estimate_size(const identity& id) {
  degree_backend backend;
  try {
    auto const s = evaluate_sides(backend, id, [&](const binding& b, std::size_t) {
      degree_backend::value v;
      v.rows = 1;
      v.cols = lang::components(b.kind);
      v.complex = lang::is_complex(b.kind);
      for (std::size_t k = 0; k < v.cols; ++k) v.elements.push_back(backend.input());
      return v;
    });
    size_estimate out;
    out.degree = 0;
    for (std::size_t k = 0; k < s.lhs.size(); ++k) {
      degree const r = backend.subtract(s.lhs.elements[k], s.rhs.elements[k]);
      out.terms = std::max(out.terms, r.terms);
      if (!r.rational) out.degree.reset();
      else if (out.degree) out.degree = std::max(*out.degree, r.numerator);
    }
    return out;
  } catch (const error&) {
    return std::nullopt;  // a side the other backends evaluate is evaluated here too; this one reads no values
  }
}

std::optional<std::size_t> numerator_degree_bound(const identity& id) {
  auto const s = estimate_size(id);
  return s ? s->degree : std::nullopt;
}

}  // namespace mathc::proofs

static_assert(mathc::lang::backend<mathc::proofs::degree_backend>);
