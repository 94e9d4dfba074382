// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/quat.cpp: the symbol registry and the conversions between GiNaC expressions and doubles.
// Twin: core/quat.cpp.
#include "symbolic/quat.hpp"

#include "symbolic/certified.hpp"

#include "core/lang/error.hpp"
#include "symbolic/format.hpp"

#include <cln/dfloat.h>
#include <cln/real.h>

#include <cmath>
#include <limits>
#include <map>
#include <mutex>

namespace mathc::sym {

quat x0() { return {1, 0, 0, 0}; }

quat zero() { return {0, 0, 0, 0}; }

GiNaC::realsymbol symbol(const std::string& name) {
  // std::less<> lets find() take the name without building a second string; the mutex because the runner may
  // evaluate identities on several threads, and two symbols of one name would never compare equal.
  static std::map<std::string, GiNaC::realsymbol, std::less<>> registry;
  static std::mutex lock;
  std::lock_guard<std::mutex> const guard(lock);
  auto const found = registry.find(name);
  if (found != registry.end()) return found->second;
  return registry.emplace(name, GiNaC::realsymbol(name)).first->second;
}

quat quat_symbols(std::string_view name) {
  std::string const n(name);
  return {symbol(n + "0"), symbol(n + "1"), symbol(n + "2"), symbol(n + "3")};
}

cquat cquat_symbols(std::string_view name) {
  std::string const n(name);
  return {quat_symbols(n + "r"), quat_symbols(n + "i")};
}

complex complex_symbol(std::string_view name) {
  std::string const n(name);
  return {symbol(n + "r"), symbol(n + "i")};
}

quat add(const quat& u, const quat& v) { return {u[0] + v[0], u[1] + v[1], u[2] + v[2], u[3] + v[3]}; }

quat subtract(const quat& u, const quat& v) { return {u[0] - v[0], u[1] - v[1], u[2] - v[2], u[3] - v[3]}; }

quat scale(const GiNaC::ex& s, const quat& u) { return {s * u[0], s * u[1], s * u[2], s * u[3]}; }

cquat add(const cquat& a, const cquat& b) { return {add(a.re, b.re), add(a.im, b.im)}; }

cquat subtract(const cquat& a, const cquat& b) { return {subtract(a.re, b.re), subtract(a.im, b.im)}; }

cquat scale(const GiNaC::ex& s, const cquat& a) { return {scale(s, a.re), scale(s, a.im)}; }

cquat make_cquat(const quat& re, const quat& im) { return {re, im}; }

cquat make_cquat(const quat& re) { return {re, zero()}; }

GiNaC::ex from_numeric(double x) {
  if (!std::isfinite(x)) throw error("from_numeric: " + std::to_string(x) + " has no exact rational value");
  // GiNaC::numeric(double) would keep a floating-point number, which contaminates every exact coefficient it
  // meets; cln::rational is the exact value of the double-float. CLN has no subnormal double-floats (cl_DF
  // throws an underflow on 5e-324): those are their 53-bit mantissa times a power of two, exactly.
  if (x != 0 && std::abs(x) < std::numeric_limits<double>::min()) {
    int exponent = 0;
    double const mantissa = std::frexp(x, &exponent);  // x = mantissa * 2^exponent, 0.5 <= |mantissa| < 1
    auto const integer = static_cast<long long>(std::ldexp(mantissa, 53));
    return GiNaC::numeric(cln::cl_I(integer)).mul(GiNaC::numeric(2).power(exponent - 53));
  }
  return GiNaC::numeric(cln::cl_N(cln::rational(cln::cl_DF(x))));
}

complex from_numeric(num::complex z) { return {from_numeric(z.real()), from_numeric(z.imag())}; }

quat from_numeric(const num::quat& u) {
  return {from_numeric(u[0]), from_numeric(u[1]), from_numeric(u[2]), from_numeric(u[3])};
}

cquat from_numeric(const num::cquat& a) {
  return {from_numeric(num::quat(a.real())), from_numeric(num::quat(a.imag()))};
}

double to_numeric(const GiNaC::ex& x) {
  if (std::optional<double> const d = to_double(x)) return *d;  // certified where a ball is found
  GiNaC::ex const value = x.evalf();
  if (GiNaC::is_a<GiNaC::numeric>(value)) {
    GiNaC::numeric const& n = GiNaC::ex_to<GiNaC::numeric>(value);
    if (n.is_real()) {
      double const d = n.to_double();
      if (std::isfinite(d)) return d;
      throw error("to_numeric: " + format_number(x) + " is outside the range of a double");
    }
  }
  throw error("to_numeric: " + format_number(x) + " does not evaluate to a real number");
}

num::complex to_numeric(const complex& z) { return {to_numeric(z.re), to_numeric(z.im)}; }

num::quat to_numeric(const quat& u) {
  return num::quat(to_numeric(u[0]), to_numeric(u[1]), to_numeric(u[2]), to_numeric(u[3]));
}

num::cquat to_numeric(const cquat& a) { return num::make_cquat(to_numeric(a.re), to_numeric(a.im)); }

void bind(GiNaC::exmap& m, std::string_view name, double x) { m[symbol(std::string(name))] = from_numeric(x); }

void bind(GiNaC::exmap& m, std::string_view name, num::complex z) {
  complex const s = complex_symbol(name);
  m[s.re] = from_numeric(z.real());
  m[s.im] = from_numeric(z.imag());
}

void bind(GiNaC::exmap& m, std::string_view name, const num::quat& u) {
  quat const s = quat_symbols(name);
  for (int k = 0; k < 4; ++k) m[s[k]] = from_numeric(u[k]);
}

void bind(GiNaC::exmap& m, std::string_view name, const num::cquat& a) {
  cquat const s = cquat_symbols(name);
  for (int k = 0; k < 4; ++k) {
    m[s.re[k]] = from_numeric(a[k].real());
    m[s.im[k]] = from_numeric(a[k].imag());
  }
}

// The keys are plain symbols, so GiNaC need not treat them as patterns.
unsigned const no_pattern = GiNaC::subs_options::no_pattern;

GiNaC::ex subs(const GiNaC::ex& x, const GiNaC::exmap& m) { return x.subs(m, no_pattern); }

complex subs(const complex& z, const GiNaC::exmap& m) { return {z.re.subs(m, no_pattern), z.im.subs(m, no_pattern)}; }

quat subs(const quat& u, const GiNaC::exmap& m) {
  return {u[0].subs(m, no_pattern), u[1].subs(m, no_pattern), u[2].subs(m, no_pattern), u[3].subs(m, no_pattern)};
}

cquat subs(const cquat& a, const GiNaC::exmap& m) { return {subs(a.re, m), subs(a.im, m)}; }

}  // namespace mathc::sym
