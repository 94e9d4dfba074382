// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/symbolic_backend.cpp: complex scalars as pairs of real expressions, quaternion operations by
// symbolic/'s functions. Nothing is expanded here: results stay as GiNaC builds them, and normal() is called
// only to decide a zero (a divisor, a singular matrix; after a test at one point) and on matrix entries.
// Twin: core/numeric_backend.cpp.
#include "symbolic/symbolic_backend.hpp"

#include "core/lang/backend.hpp"
#include "core/lang/error.hpp"
#include "core/format.hpp"
#include "symbolic/cb.hpp"
#include "symbolic/certified.hpp"
#include "symbolic/det.hpp"
#include "symbolic/format.hpp"
#include "symbolic/hamilton.hpp"
#include "symbolic/inverse.hpp"
#include "symbolic/norm.hpp"
#include "symbolic/residual.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace mathc::sym {
namespace {

using GiNaC::ex;
using element = symbolic_backend::element;
using quat4 = symbolic_backend::quat4;

/// Above this, `z^n` of a complex z is refused: its exact rational coefficients would grow without bound.
long const max_complex_exponent = 4096;

/// Exact powers are refused above these sizes rather than computed until memory runs out: a rational result of
/// more than max_exact_bits bits (`2^1e300`), or a power above max_symbolic_exponent of anything else.
double const max_exact_bits = double(1 << 20);
long const max_symbolic_exponent = 1 << 16;

/// An upper bound on the bits of the rational numbers GiNaC computes at once when it evaluates a power of `e`:
/// the numbers, powers and products it multiplies out eagerly (`(2^1277777 * 2^(13/25))^1.5` raises 2^1277777).
/// A sum is not multiplied out until it is expanded, so it counts nothing.
double eager_bits(const ex& e) {
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    GiNaC::numeric const n = GiNaC::ex_to<GiNaC::numeric>(e);
    double bits = 0;
    for (const GiNaC::numeric& part : {n.real(), n.imag()})
      if (part.is_rational() && !part.is_zero() && GiNaC::abs(part) != 1)
        bits = std::max(bits, double(std::max(part.numer().int_length(), part.denom().int_length())));
    return bits;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    ex const exponent = e.op(1);
    if (!GiNaC::is_a<GiNaC::numeric>(exponent) || !GiNaC::ex_to<GiNaC::numeric>(exponent).is_rational()) return 0;
    return eager_bits(e.op(0)) * GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(exponent)).to_double();
  }
  double bits = 0;
  if (GiNaC::is_a<GiNaC::mul>(e))
    for (const ex& factor : e) bits += eager_bits(factor);
  return bits;
}

/// Throws when `base^exponent` is a power too large to compute exactly. A rational exponent counts as well as an
/// integer one: GiNaC computes 2^(p/q) through the integer power 2^floor(p/q), found by the fuzzer as
/// `2^255555555555.5`, and distributes it over a product, `(2^1277777.52)^1277777.5`.
void check_power_size(const ex& base, const ex& exponent) {
  if (!GiNaC::is_a<GiNaC::numeric>(exponent) || !GiNaC::ex_to<GiNaC::numeric>(exponent).is_rational()) return;
  GiNaC::numeric const n = GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(exponent));
  if (n.to_double() * eager_bits(base) > max_exact_bits) {
    auto brief = [](const ex& x) {  // 1e+300, not its 301 digits
      if (eager_bits(x) <= 64) {
        std::string const exact = sym::format_number(x);
        if (exact.size() <= 20) return exact;
      }
      std::optional<double> const value = sym::to_double(x);
      if (value && std::isfinite(*value)) return num::format_number(*value);
      return "(a number of " + num::format_number(eager_bits(x)) + " bits)";
    };
    throw error("^: " + brief(base) + "^" + brief(exponent) + " has more than 2^20 bits, too many to compute exactly");
  }
  if (!GiNaC::is_a<GiNaC::numeric>(base) && n.is_integer() && n > max_symbolic_exponent)
    throw error("^: a power above " + std::to_string(max_symbolic_exponent) + " is too large to expand exactly");
}

/// The shortest decimal that reads back as `x` (%.{p}e for the least p that round-trips), as an exact rational.
ex shortest_decimal(double x) {
  if (!std::isfinite(x)) return sym::from_numeric(x);  // throws: no exact value
  if (x == 0) return 0;
  char text[40];
  int digits = 1;
  for (; digits < 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*e", digits - 1, x);
    if (std::strtod(text, nullptr) == x) break;
  }
  std::snprintf(text, sizeof text, "%.*e", digits - 1, x);
  // text is [-]d.ddd...e[+-]xx: the mantissa's digits form an integer m, and x = m * 10^(xx - (digits - 1)).
  long long mantissa = 0;
  const char* p = text;
  bool const negative = *p == '-';
  if (negative) ++p;
  for (; *p != 'e'; ++p)
    if (*p != '.') mantissa = mantissa * 10 + (*p - '0');
  long const exponent = std::strtol(p + 1, nullptr, 10) - (digits - 1);
  GiNaC::numeric value(static_cast<long>(mantissa));
  value = value * GiNaC::numeric(10).power(GiNaC::numeric(exponent));
  return negative ? ex(-value) : ex(value);
}



/// The value of an expression free of symbols, for messages: from a certified ball (sym::to_double).
std::optional<double> real_constant(const ex& e) { return sym::to_double(e); }

bool is_integer(const ex& e) { return GiNaC::is_a<GiNaC::numeric>(e) && GiNaC::ex_to<GiNaC::numeric>(e).is_integer(); }

element real_element(ex re) { return {std::move(re), 0}; }

sym::quat real_quat(const quat4& q) { return {q[0].re, q[1].re, q[2].re, q[3].re}; }
sym::cquat complex_quat(const quat4& q) {
  return {{q[0].re, q[1].re, q[2].re, q[3].re}, {q[0].im, q[1].im, q[2].im, q[3].im}};
}

quat4 from(const sym::quat& q) {
  return {real_element(q[0]), real_element(q[1]), real_element(q[2]), real_element(q[3])};
}
quat4 from(const sym::cquat& a) {
  return {element{a.re[0], a.im[0]}, element{a.re[1], a.im[1]}, element{a.re[2], a.im[2]}, element{a.re[3], a.im[3]}};
}

/// An entry of a complex matrix result, n/d after normal(), split as n*conj(d) / (d*conj(d)): with real symbols
/// the denominator is real and the numerator a polynomial whose real and imaginary parts GiNaC separates.
element split(const ex& entry, bool real) {
  if (real) return real_element(GiNaC::normal(entry));
  ex const fraction = GiNaC::normal(entry).numer_denom();
  ex const d = fraction.op(1), d_conj = d.conjugate();
  ex const n = GiNaC::expand(fraction.op(0) * d_conj);
  ex const den = GiNaC::expand(d * d_conj).real_part();
  return {GiNaC::normal(n.real_part() / den), GiNaC::normal(n.imag_part() / den)};
}

bool is_real_matrix(const symbolic_backend::value& m) {
  for (const auto& e : m.elements)
    if (!sym::is_zero(e.im)) return false;
  return true;
}

GiNaC::matrix ginac_matrix(const symbolic_backend::value& m, bool real) {
  GiNaC::matrix out(m.rows, m.cols);
  for (std::size_t r = 0; r < m.rows; ++r)
    for (std::size_t c = 0; c < m.cols; ++c) out(r, c) = real ? m(r, c).re : m(r, c).re + GiNaC::I * m(r, c).im;
  return out;
}

}  // namespace

GiNaC::numeric decimal_value(double x) { return GiNaC::ex_to<GiNaC::numeric>(shortest_decimal(x)); }

GiNaC::numeric literal_value(const lang::number& n) {
  if (n.digits.empty()) return decimal_value(n.value);
  // digits ['.' digits] [('e'|'E') ['+'|'-'] digits], as the lexer took it: the digits form an integer m, and the
  // value is m * 10^(exponent - digits after the point).
  std::string mantissa;
  long exponent = 0;
  std::size_t at = 0;
  std::string_view const d = n.digits;
  for (bool fraction = false; at < d.size() && d[at] != 'e' && d[at] != 'E'; ++at) {
    if (d[at] == '.') fraction = true;
    else {
      mantissa += d[at];
      exponent -= fraction ? 1 : 0;
    }
  }
  mantissa.erase(0, std::min(mantissa.find_first_not_of('0'), mantissa.size()));
  if (mantissa.empty()) return 0;  // 0e999999999 is 0, without computing 10^999999999
  // The lexer gave the literal a finite double, so the written exponent is within the digits' count of double's.
  if (at < d.size()) exponent += std::strtol(std::string(d.substr(at + 1)).c_str(), nullptr, 10);
  GiNaC::numeric const m(cln::cl_I(mantissa.c_str()));
  return m * GiNaC::numeric(10).power(GiNaC::numeric(exponent));
}

element symbolic_backend::constant(std::complex<double> c) const {
  return {shortest_decimal(c.real()), shortest_decimal(c.imag())};
}

element symbolic_backend::literal(const lang::number& n) const {
  GiNaC::numeric const v = literal_value(n);
  return n.imaginary ? element{0, v} : element{v, 0};
}

std::optional<double> symbolic_backend::as_integer(const element& e) const {
  if (!sym::is_constant(e.re) || !sym::is_constant(e.im)) return std::nullopt;
  std::optional<bool> const real = sym::is_zero_constant(e.im);
  if (!real) throw error("whether " + sym::format_number(e.im) + " is 0 cannot be decided");
  if (!*real) throw error(sym::format_number(e) + " is not real");
  sym::integer_decision const k = sym::decide_integer(e.re);
  switch (k.what) {
    case sym::integer_decision::kind::integer: return k.value.to_double();
    case sym::integer_decision::kind::not_integer: {  // a rational says it all; a root needs its value beside it
      std::optional<double> const d = sym::to_double(e.re);
      bool const rounds_to_integer = d && std::floor(*d) == *d;  // Math-c's doubles disagree: say so
      throw error(sym::format_number(e.re) + " is not an integer" +
                  (GiNaC::is_a<GiNaC::numeric>(e.re) ? "" : " (about " + sym::approximate(e.re) + ")") +
                  (rounds_to_integer ? "; in doubles it is " + num::format_number(*d) + ", but verdicts are about "
                                       "exact values" : ""));
    }
    case sym::integer_decision::kind::undecided: break;
  }
  throw error("whether " + sym::format_number(e.re) + " is an integer cannot be decided (about " +
              sym::approximate(e.re) + ")");
}

element symbolic_backend::add(const element& a, const element& b) const { return {a.re + b.re, a.im + b.im}; }

element symbolic_backend::subtract(const element& a, const element& b) const { return {a.re - b.re, a.im - b.im}; }

element symbolic_backend::multiply(const element& a, const element& b) const {
  if (a.im.is_zero() && b.im.is_zero()) return real_element(a.re * b.re);
  return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
}

element symbolic_backend::divide(const element& a, const element& b) const {
  // A constant not shown to be non-zero counts as 0 for the refusal, and as possibly non-zero for the formula.
  if (sym::is_zero(b.im) && sym::is_zero(b.re)) throw error("division by zero", error_kind::domain);
  if (sym::is_exactly_zero(b.im)) {
    if (!sym::is_constant(b.re)) nonzero_->push_back(b.re);
    return {a.re / b.re, a.im / b.re};
  }
  // (ar + i ai) / (br + i bi) = ((ar br + ai bi) + i (ai br - ar bi)) / (br^2 + bi^2)
  ex const magnitude2 = b.re * b.re + b.im * b.im;
  if (!sym::is_constant(magnitude2)) nonzero_->push_back(magnitude2);
  return {(a.re * b.re + a.im * b.im) / magnitude2, (a.im * b.re - a.re * b.im) / magnitude2};
}

element symbolic_backend::power(const element& a, const element& b_written, bool complex_kind) const {
  // A constant exponent that is an integer exactly is that integer ((1+sqrt(11))*(sqrt(11)-1) - 8 is 2): the
  // power of a negative base is then real, and the degree rule applies.
  element b = b_written;
  if (sym::is_constant(b.re) && !GiNaC::is_a<GiNaC::numeric>(b.re) && b.im.is_zero()) {
    sym::integer_decision const k = sym::decide_integer(b.re);
    if (k.what == sym::integer_decision::kind::integer) b.re = k.value;
  }
  if (b.re.is_zero() && b.im.is_zero()) return real_element(1);  // x^0 = 1, 0^0 included, as std::pow
  if (!complex_kind || (a.im.is_zero() && b.im.is_zero())) {
    ex const& base = a.re;
    ex const& exponent = b.re;
    auto const base_value = real_constant(base), exponent_value = real_constant(exponent);  // for messages
    // Signs of constants are certified (symbolic/certified.hpp): -1e-400 is negative, not -0.0.
    bool const base_constant = sym::is_constant(base);
    std::optional<int> const base_sign = base_constant ? sym::sign_of(base) : std::nullopt;
    if (base_constant && !base_sign && (!is_integer(exponent) || GiNaC::ex_to<GiNaC::numeric>(exponent).is_negative()))
      throw error(
          "^: the sign of " + sym::format_number(base) + " cannot be decided (about " + sym::approximate(base) + ")",
          error_kind::domain);
    if (base_sign == 0 && sym::is_constant(exponent)) {
      std::optional<int> const exponent_sign = sym::sign_of(exponent);
      if (!exponent_sign)
        throw error("^: the sign of the exponent " + sym::format_number(exponent) + " cannot be decided",
                    error_kind::domain);
      if (*exponent_sign < 0) throw error("division by zero", error_kind::domain);
    }
    if (base_sign == -1 && !is_integer(exponent)) {
      if (!complex_kind)
        throw error("^: " + num::format_number(*base_value) + "^" +
                        (exponent_value ? num::format_number(*exponent_value) : sym::format_number(exponent)) +
                        " has no real value (a complex operand gives the complex one)",
                    error_kind::domain);
      // The principal value: (-r)^y = r^y (cos(pi y) + i sin(pi y)).
      check_power_size(-base, exponent);
      ex const magnitude = GiNaC::pow(-base, exponent);
      return {magnitude * GiNaC::cos(GiNaC::Pi * exponent), magnitude * GiNaC::sin(GiNaC::Pi * exponent)};
    }
    if (!complex_kind || base_constant || is_integer(exponent)) {
      check_power_size(base, exponent);
      // Only a constant exponent that is not an integer makes a negative base undefined: k^(m + 1/2) is -1 at
      // k = -1, m = 1/2.
      if (!base_constant && GiNaC::is_a<GiNaC::numeric>(exponent) && !is_integer(exponent))
        nonnegative_->push_back(base);
      return real_element(GiNaC::pow(base, exponent));
    }
  }
  if (!b.im.is_zero() || !is_integer(b.re))
    throw error("^: non-integer power of a complex value is not supported symbolically");
  GiNaC::numeric const n = GiNaC::ex_to<GiNaC::numeric>(b.re);
  if (GiNaC::abs(n) > max_complex_exponent)
    throw error("^: an integer power above " + std::to_string(max_complex_exponent) +
                " of a complex value is not supported symbolically");
  check_power_size(a.re, n);
  check_power_size(a.im, n);
  long k = std::labs(n.to_long());
  element result = real_element(1), square = a;
  for (; k > 0; k >>= 1) {
    if (k & 1) result = multiply(result, square);
    if (k > 1) square = multiply(square, square);
  }
  return n.is_negative() ? divide(real_element(1), result) : result;
}

element symbolic_backend::negate(const element& a) const { return {-a.re, -a.im}; }

element symbolic_backend::cconj(const element& a, bool) const { return {a.re, -a.im}; }

element symbolic_backend::real(const element& a, bool) const { return real_element(a.re); }

element symbolic_backend::imag(const element& a, bool) const { return real_element(a.im); }

// |x| = sqrt(x^2): the roots method then knows it (t >= 0, t^2 = x^2), where GiNaC's abs() is opaque to it.
element symbolic_backend::abs(const element& a, bool) const {
  if (a.im.is_zero()) return real_element(GiNaC::sqrt(a.re * a.re));
  return real_element(GiNaC::sqrt(a.re * a.re + a.im * a.im));
}

element symbolic_backend::sqrt(const element& a, bool complex_kind) const {
  // Signs of constants are certified (symbolic/certified.hpp), never read from a double: -1e-400 is negative.
  auto const re = real_constant(a.re);  // for messages
  if (!complex_kind) {
    std::optional<int> const sign = sym::sign_of(a.re);
    if (sign == -1)
      throw error("sqrt: " + (re ? num::format_number(*re) : sym::format_number(a.re)) +
                      " is negative (a complex argument gives the complex root)",
                  error_kind::domain);
    if (!sign && sym::is_constant(a.re))
      throw error(
          "sqrt: the sign of " + sym::format_number(a.re) + " cannot be decided (about " + sym::approximate(a.re) + ")",
          error_kind::domain);
    if (!sym::is_constant(a.re)) nonnegative_->push_back(a.re);
    return real_element(GiNaC::sqrt(a.re));
  }
  if (!sym::is_constant(a.re) || !sym::is_constant(a.im))
    throw error("sqrt: the complex root of a symbolic value is not supported symbolically");
  std::optional<int> const re_sign = sym::sign_of(a.re), im_sign = sym::sign_of(a.im);
  if (!re_sign || !im_sign)
    throw error(
        "sqrt: the signs of " + sym::format_number(a.re) + " and " + sym::format_number(a.im) + " cannot be decided",
        error_kind::domain);
  if (*im_sign == 0) {
    if (*re_sign >= 0) return real_element(GiNaC::sqrt(a.re));
    return {0, GiNaC::sqrt(-a.re)};
  }
  // The principal root of re + i im: sqrt((|z| + re)/2) + i sign(im) sqrt((|z| - re)/2).
  ex const magnitude = GiNaC::sqrt(a.re * a.re + a.im * a.im);
  ex const root_im = GiNaC::sqrt((magnitude - a.re) / 2);
  return {GiNaC::sqrt((magnitude + a.re) / 2), *im_sign < 0 ? ex(-root_im) : root_im};
}

element symbolic_backend::cos(const element& a, bool) const {
  if (a.im.is_zero()) return real_element(GiNaC::cos(a.re));
  return {GiNaC::cos(a.re) * GiNaC::cosh(a.im), -GiNaC::sin(a.re) * GiNaC::sinh(a.im)};
}

element symbolic_backend::sin(const element& a, bool) const {
  if (a.im.is_zero()) return real_element(GiNaC::sin(a.re));
  return {GiNaC::sin(a.re) * GiNaC::cosh(a.im), GiNaC::cos(a.re) * GiNaC::sinh(a.im)};
}

quat4 symbolic_backend::hamilton(const quat4& a, const quat4& b, bool complex_kind, quat_mode mode) const {
  if (complex_kind) return from(sym::hamilton(complex_quat(a), complex_quat(b), mode));
  return from(sym::hamilton(real_quat(a), real_quat(b)));
}

quat4 symbolic_backend::cb(const quat4& a, const quat4& b, bool complex_kind, quat_mode mode) const {
  if (complex_kind) return from(sym::cb(complex_quat(a), complex_quat(b), mode));
  return from(sym::cb(real_quat(a), real_quat(b)));
}

quat4 symbolic_backend::conj(const quat4& a, bool complex_kind) const {
  if (complex_kind) return from(sym::conj(complex_quat(a)));
  return from(sym::conj(real_quat(a)));
}

quat4 symbolic_backend::qinv(const quat4& a, bool complex_kind, quat_mode mode) const {
  if (complex_kind) return from(sym::qinv(complex_quat(a), mode));
  return from(sym::qinv(real_quat(a)));
}

quat4 symbolic_backend::cinv(const quat4& a, bool, quat_mode) const { return from(sym::cinv(real_quat(a))); }

quat4 symbolic_backend::det(const quat4& a, bool complex_kind, quat_mode) const {
  if (complex_kind) return from(sym::det(complex_quat(a)));
  return from(sym::det(sym::make_cquat(real_quat(a))));
}

quat4 symbolic_backend::unit_v(const quat4& a, bool complex_kind, quat_mode) const {
  if (complex_kind) return from(sym::unit_v(complex_quat(a)));
  return from(sym::unit_v(real_quat(a)));
}

element symbolic_backend::sumsq(const value& x) const {
  const std::vector<element>& v = x.elements;
  if (v.size() == 4) {
    quat4 const q{v[0], v[1], v[2], v[3]};
    return real_element(sym::sumsq(complex_quat(q)));
  }
  ex sum = 0;
  for (const auto& e : v) sum += e.re * e.re + e.im * e.im;
  return real_element(sum);
}

element symbolic_backend::dot(const value& x, const value& y) const {
  const std::vector<element>& a = x.elements;
  const std::vector<element>& b = y.elements;
  if (a.size() == 4 && b.size() == 4) {
    sym::complex const d =
        sym::dot(complex_quat(quat4{a[0], a[1], a[2], a[3]}), complex_quat(quat4{b[0], b[1], b[2], b[3]}));
    return d;
  }
  element sum = real_element(0);
  for (std::size_t k = 0; k < a.size(); ++k) sum = add(sum, multiply(cconj(a[k], true), b[k]));  // Octave conjugates a
  return sum;
}

element symbolic_backend::unit_v(const element& x, bool complex_kind) const {
  if (complex_kind) return sym::unit_v(x);
  return real_element(sym::unit_v(x.re));
}

element symbolic_backend::heronf(const element& a, const element& b, const element& c, bool) const {
  return real_element(sym::heronf(a.re, b.re, c.re));
}

std::vector<element> symbolic_backend::inv(const value& square) const {
  bool const real = is_real_matrix(square);
  GiNaC::matrix const m = ginac_matrix(square, real);
  if (sym::is_zero(m.determinant()))
    throw error("inv: the " + lang::shape_of(square) + " matrix is singular", error_kind::domain);
  GiNaC::matrix const inverse = m.inverse();
  std::vector<element> out;
  for (std::size_t c = 0; c < square.cols; ++c)
    for (std::size_t r = 0; r < square.rows; ++r) out.push_back(split(inverse(r, c), real));
  return out;
}

element symbolic_backend::det(const value& square) const {
  bool const real = is_real_matrix(square);
  return split(ginac_matrix(square, real).determinant(), real);
}

symbolic_backend::value symbolic_input(std::string_view name, lang::input_kind kind) {
  symbolic_backend::value v;
  v.rows = 1;
  v.cols = lang::components(kind);
  v.complex = lang::is_complex(kind);
  switch (kind) {
    case lang::input_kind::real: v.elements = {real_element(sym::symbol(std::string(name)))}; break;
    case lang::input_kind::complex: v.elements = {sym::complex_symbol(name)}; break;
    case lang::input_kind::quat: {
      quat4 const q = from(sym::quat_symbols(name));
      v.elements.assign(q.begin(), q.end());
      break;
    }
    case lang::input_kind::cquat: {
      quat4 const q = from(sym::cquat_symbols(name));
      v.elements.assign(q.begin(), q.end());
      break;
    }
  }
  return v;
}

namespace {

/// ex::subs for a map from symbols, visiting each distinct subexpression once: GiNaC's subs walks the tree, and
/// a quotient such as qinv(U) refers to its denominator sumsq(U) from every component, so a nested inverse is a
/// small graph but an exponentially large tree. Keyed by the expression (hash, then structure), not by address:
/// the operands of a sum or product are built afresh by op(), so an address is reused by unrelated temporaries.
class shared_subs : public GiNaC::map_function {
 public:
  explicit shared_subs(const GiNaC::exmap& m) : m_(m) {}

  ex operator()(const ex& e) override {
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
      auto const found = m_.find(e);
      return found == m_.end() ? e : found->second;
    }
    if (e.nops() == 0) return e;
    if (auto const found = done_.find(e); found != done_.end()) return found->second;
    ex result = e.map(*this);
    done_.emplace(e, result);
    return result;
  }

 private:
  const GiNaC::exmap& m_;
  GiNaC::exmap done_;
};

}  // namespace

symbolic_backend::value substitute(const symbolic_backend::value& v, const GiNaC::exmap& m) {
  shared_subs subs(m);
  symbolic_backend::value out = v;
  for (auto& e : out.elements) e = {subs(e.re), subs(e.im)};
  return out;
}

Eigen::MatrixXcd to_numeric(const symbolic_backend::value& v) {
  Eigen::MatrixXcd out(v.rows, v.cols);
  for (std::size_t k = 0; k < v.size(); ++k) out.data()[k] = sym::to_numeric(v.elements[k]);
  return out;
}

}  // namespace mathc::sym

static_assert(mathc::lang::backend<mathc::sym::symbolic_backend>);
