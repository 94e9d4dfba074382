// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/format.cpp: symbolic values through GiNaC's default printer.
// Twin: core/format.cpp.
#include "symbolic/format.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

namespace mathc::sym {

std::string format_number(const GiNaC::ex& x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

namespace {

bool is_sum(const GiNaC::ex& x) { return GiNaC::is_a<GiNaC::add>(x); }

/// `text` wrapped in parentheses when `x` would otherwise bind looser than a product.
std::string factor_text(const GiNaC::ex& x, const std::string& text) {
  bool const negative = GiNaC::is_a<GiNaC::numeric>(x) && GiNaC::ex_to<GiNaC::numeric>(x).is_negative();
  bool const fraction = GiNaC::is_a<GiNaC::numeric>(x) && !GiNaC::ex_to<GiNaC::numeric>(x).is_integer();
  return is_sum(x) || negative || fraction ? "(" + text + ")" : text;
}

}  // namespace

std::string format_stable(const GiNaC::ex& x) {
  if (GiNaC::is_a<GiNaC::add>(x)) {
    std::vector<std::string> terms;
    for (std::size_t k = 0; k < x.nops(); ++k) terms.push_back(format_stable(x.op(k)));
    auto key = [](const std::string& t) { return t[0] == '-' ? t.substr(1) : t; };
    std::sort(terms.begin(), terms.end(), [&](const std::string& a, const std::string& b) {
      return key(a) != key(b) ? key(a) < key(b) : a < b;
    });
    std::string out;
    for (const auto& t : terms) out += out.empty() || t[0] == '-' ? t : "+" + t;
    return out;
  }
  if (GiNaC::is_a<GiNaC::mul>(x)) {
    GiNaC::numeric coefficient = 1;
    std::vector<std::string> factors;
    for (std::size_t k = 0; k < x.nops(); ++k) {
      const GiNaC::ex& f = x.op(k);
      if (GiNaC::is_a<GiNaC::numeric>(f)) coefficient *= GiNaC::ex_to<GiNaC::numeric>(f);
      else factors.push_back(factor_text(f, format_stable(f)));
    }
    std::sort(factors.begin(), factors.end());
    std::string out;
    for (const auto& f : factors) out += (out.empty() ? "" : "*") + f;
    if (coefficient == 1) return out;
    if (coefficient == -1) return "-" + out;
    std::string const c = format_number(coefficient);
    return (coefficient.is_integer() || coefficient.is_negative() ? c : "(" + c + ")") + "*" + out;
  }
  if (GiNaC::is_a<GiNaC::power>(x)) {
    const GiNaC::ex& base = x.op(0);
    const GiNaC::ex& exponent = x.op(1);
    if (exponent.is_equal(GiNaC::numeric(1, 2))) return "sqrt(" + format_stable(base) + ")";
    std::string const b = format_stable(base);
    std::string const e = format_stable(exponent);
    bool const simple_base = GiNaC::is_a<GiNaC::symbol>(base) ||
                             (GiNaC::is_a<GiNaC::numeric>(base) && GiNaC::ex_to<GiNaC::numeric>(base).is_pos_integer());
    bool const simple_exponent = GiNaC::is_a<GiNaC::numeric>(exponent) && GiNaC::ex_to<GiNaC::numeric>(exponent).is_pos_integer();
    return (simple_base ? b : "(" + b + ")") + "^" + (simple_exponent ? e : "(" + e + ")");
  }
  if (GiNaC::is_a<GiNaC::function>(x)) {
    std::string out = GiNaC::ex_to<GiNaC::function>(x).get_name() + "(";
    for (std::size_t k = 0; k < x.nops(); ++k) out += (k ? "," : "") + format_stable(x.op(k));
    return out + ")";
  }
  return format_number(x);
}

std::string format_number(const complex& z) { return format_number(z.re + GiNaC::I * z.im); }

std::string format_quat(const quat& q) {
  return "[" + format_number(q[0]) + " " + format_number(q[1]) + " " + format_number(q[2]) + " " +
         format_number(q[3]) + "]";
}

std::string format_quat(const cquat& q) {
  std::string out = "[";
  for (int k = 0; k < 4; ++k) out += (k ? " " : "") + format_number(complex{q.re[k], q.im[k]});
  return out + "]";
}

}  // namespace mathc::sym
