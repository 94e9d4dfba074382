// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/prove.hpp"

#include "core/error.hpp"
#include "core/lang/diagnostic.hpp"
#include "proofs/sides.hpp"
#include "symbolic/format.hpp"
#include "symbolic/symbolic_backend.hpp"

#include <ginac/ginac.h>

#include <algorithm>
#include <sstream>

namespace mathc::proofs {
namespace {

using GiNaC::ex;
using lang::symbolic_backend;

std::string print(const ex& e) { return sym::format_stable(e); }

/// Replaces each b^(k/2) by t^k for a new symbol t with t^2 = b, innermost roots first.
class root_eliminator : public GiNaC::map_function {
 public:
  struct root {
    GiNaC::symbol t;
    ex radicand;
  };

  ex operator()(const ex& e) override {
    if (!GiNaC::is_a<GiNaC::power>(e)) return e.map(*this);
    ex const base = e.op(0).map(*this);
    ex const exponent = e.op(1);
    if (GiNaC::is_a<GiNaC::numeric>(exponent)) {
      GiNaC::numeric const n = GiNaC::ex_to<GiNaC::numeric>(exponent);
      if (n.is_rational() && n.denom() == 2) return GiNaC::pow(root_of(base), n.numer());
    }
    return GiNaC::pow(base, exponent.map(*this));
  }

  /// `n` with every t^2 replaced by its radicand: pseudo-remainders by q t^2 - p, outermost root first.
  ex reduce(ex n) const {
    for (auto it = roots_.rbegin(); it != roots_.rend(); ++it) {
      ex const r = GiNaC::normal(it->radicand);
      ex const relation = GiNaC::denom(r) * GiNaC::pow(it->t, 2) - GiNaC::numer(r);
      n = n.expand();
      if (n.degree(it->t) >= 2) n = GiNaC::prem(n, relation, it->t);
    }
    return n.expand();
  }

  /// The roots put back, for display.
  ex restore(ex e) const {
    for (auto it = roots_.rbegin(); it != roots_.rend(); ++it) e = e.subs(it->t == GiNaC::sqrt(it->radicand));
    return e;
  }

  bool has_roots(const ex& e) const {
    for (const auto& r : roots_)
      if (e.has(r.t)) return true;
    return false;
  }

 private:
  /// The root of `base` (free of other roots' powers): an existing t when `base` equals its radicand as a
  /// rational function, 1/t when it equals the radicand's reciprocal (normal() writes both forms), else a new t.
  ex root_of(const ex& base) {
    ex const radicand = GiNaC::normal(base);
    for (const auto& r : roots_) {
      if (GiNaC::normal(r.radicand - radicand).is_zero()) return r.t;
      if (GiNaC::normal(r.radicand * radicand - 1).is_zero()) return 1 / r.t;
    }
    roots_.push_back({GiNaC::symbol("t" + std::to_string(roots_.size())), radicand});
    return roots_.back().t;
  }

  std::vector<root> roots_;
};

/// The numerator of `e` with roots eliminated and reduced: 0 exactly when `e` is identically 0.
ex reduced_numerator(root_eliminator& roots, const ex& e) {
  ex const without_roots = roots(e);
  return roots.reduce(GiNaC::numer(GiNaC::normal(without_roots)));
}

/// A sum of squares with positive coefficients: it vanishes only where all its variables do.
bool is_sum_of_squares(const ex& f) {
  ex const e = f.expand();
  auto square_term = [](const ex& term) {
    ex coefficient = 1;
    auto even = [](const ex& factor) {
      return GiNaC::is_a<GiNaC::power>(factor) && GiNaC::is_a<GiNaC::numeric>(factor.op(1)) &&
             GiNaC::ex_to<GiNaC::numeric>(factor.op(1)).is_even();
    };
    if (GiNaC::is_a<GiNaC::mul>(term)) {
      for (std::size_t k = 0; k < term.nops(); ++k) {
        const ex& factor = term.op(k);
        if (GiNaC::is_a<GiNaC::numeric>(factor)) coefficient = factor;
        else if (!even(factor)) return false;
      }
    } else if (!even(term)) {
      return false;
    }
    return GiNaC::ex_to<GiNaC::numeric>(coefficient).is_positive();
  };
  if (GiNaC::is_a<GiNaC::add>(e)) {
    for (std::size_t k = 0; k < e.nops(); ++k)
      if (!GiNaC::is_a<GiNaC::numeric>(e.op(k)) && !square_term(e.op(k))) return false;
    return true;
  }
  return square_term(e);
}

/// `sumsq(X) - sumsq(Y)` when `f` is that, up to sign, for two of the identity's quaternion inputs.
std::optional<std::string> recognise(const identity& id, const ex& f) {
  std::vector<std::pair<std::string, ex>> norms;
  for (const auto& b : id.scope)
    if (b->from == binding::source::input && lang::components(b->kind) == 4) {
      symbolic_backend::value const v = lang::symbolic_input(b->name, b->kind);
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
    for (const auto& [y, ny] : norms) {
      if (x == y) continue;
      if ((f - (nx - ny)).expand().is_zero() || (f + (nx - ny)).expand().is_zero())
        return "sumsq(" + x + ") - sumsq(" + y + ")";
    }
  return std::nullopt;
}

/// Factors with more terms than this are left in the residual: no one reads them as a condition.
constexpr std::size_t max_condition_terms = 16;

/// The factors of `g` that can be conditions: bases of its non-constant factors that are not sums of squares.
std::vector<ex> condition_factors(const ex& g) {
  std::vector<ex> out;
  ex const f = GiNaC::factor(g);
  auto consider = [&](ex factor) {
    if (GiNaC::is_a<GiNaC::power>(factor)) factor = factor.op(0);
    if (GiNaC::is_a<GiNaC::numeric>(factor) || is_sum_of_squares(factor)) return;
    ex const terms = factor.expand();
    if (GiNaC::is_a<GiNaC::add>(terms) && terms.nops() > max_condition_terms) return;
    for (const auto& seen : out)
      if ((seen - factor).expand().is_zero() || (seen + factor).expand().is_zero()) return;
    out.push_back(factor);
  };
  if (GiNaC::is_a<GiNaC::mul>(f)) {
    for (std::size_t k = 0; k < f.nops(); ++k) consider(f.op(k));
  } else {
    consider(f);
  }
  return out;
}

/// Whether `n` vanishes wherever `g` does: g divides it, or it does after eliminating one variable with g.
bool vanishes_where(root_eliminator& roots, const ex& n, const ex& g) {
  if (n.is_zero()) return true;
  ex quotient;
  if (GiNaC::divide(n, g, quotient)) return true;
  for (GiNaC::const_preorder_iterator it = g.preorder_begin(); it != g.preorder_end(); ++it) {
    if (!GiNaC::is_a<GiNaC::symbol>(*it)) continue;
    ex const x = *it;
    int const degree = g.degree(x);
    if (degree == 1) {
      ex const solution = -g.coeff(x, 0) / g.coeff(x, 1);
      if (reduced_numerator(roots, n.subs(x == solution)).is_zero()) return true;
    } else if (degree == 2 && n.degree(x) >= 2) {
      if (roots.reduce(GiNaC::prem(n, g, x)).is_zero()) return true;
    }
  }
  return false;
}

}  // namespace

proof prove(const identity& id) {
  proof out;
  symbolic_backend backend;
  sides<symbolic_backend> s;
  try {
    s = evaluate_sides(backend, id, [](const binding& b, std::size_t) { return lang::symbolic_input(b.name, b.kind); });
  } catch (const error& e) {
    out.message = e.what();
    return out;
  }

  root_eliminator roots;
  std::vector<std::pair<std::string, ex>> numerators;  // component label, reduced numerator
  std::vector<std::string> residual;
  for (std::size_t k = 0; k < s.lhs.size(); ++k) {
    // Roots are replaced before anything is normal()ised: normal() rewrites the radicands inside roots.
    ex const re = s.lhs.elements[k].re - s.rhs.elements[k].re;
    ex const im = s.lhs.elements[k].im - s.rhs.elements[k].im;
    std::string const label = s.lhs.size() == 1 ? "" : "[" + std::to_string(k) + "] = ";
    ex const n_re = reduced_numerator(roots, re), n_im = reduced_numerator(roots, im);
    if (!n_re.is_zero()) numerators.emplace_back(label, n_re);
    if (!n_im.is_zero()) numerators.emplace_back(label + "i*", n_im);
    if (!n_re.is_zero() || !n_im.is_zero()) {
      std::string text = label;
      if (!n_re.is_zero()) text += print(GiNaC::normal(re));
      if (!n_im.is_zero()) text += (n_re.is_zero() ? "" : " + ") + std::string("i*(") + print(GiNaC::normal(im)) + ")";
      residual.push_back(text);
    }
  }

  if (numerators.empty()) {
    out.outcome = proof::status::zero;
    return out;
  }

  if (s.given_lhs) {
    std::vector<ex> conditions;
    for (std::size_t k = 0; k < s.given_lhs->size(); ++k) {
      for (const ex& d : {s.given_lhs->elements[k].re - s.given_rhs->elements[k].re,
                          s.given_lhs->elements[k].im - s.given_rhs->elements[k].im}) {
        ex const g = reduced_numerator(roots, d);
        if (!g.is_zero()) conditions.push_back(g);
      }
    }
    bool all = !conditions.empty();
    for (const auto& [label, n] : numerators) {
      bool any = false;
      for (const auto& g : conditions) any = any || vanishes_where(roots, n, g);
      all = all && any;
    }
    if (all) {
      out.outcome = proof::status::zero;
      return out;
    }
  }

  out.outcome = proof::status::nonzero;
  out.residual = residual;
  ex common = numerators[0].second;
  for (std::size_t k = 1; k < numerators.size(); ++k) common = GiNaC::gcd(common, numerators[k].second);
  std::vector<ex> const factors = condition_factors(common);
  if (!factors.empty()) {
    std::vector<std::string> pieces;
    for (const auto& f : factors) {
      ex const shown = roots.restore(f);
      std::string const piece = recognise(id, shown).value_or(print(shown));
      bool const sum = piece.find_first_of("+-", 1) != std::string::npos;
      pieces.push_back(factors.size() > 1 && sum ? "(" + piece + ")" : piece);
    }
    std::sort(pieces.begin(), pieces.end());  // GiNaC's factor order changes from one process to the next
    std::string text;
    for (const auto& p : pieces) text += (text.empty() ? "" : " * ") + p;
    out.condition = text;
  }
  return out;
}

std::string serialize(const proof& p) {
  std::string out = std::to_string(static_cast<int>(p.outcome)) + "\n";
  auto field = [&](const char* tag, const std::string& s) {
    std::string escaped;
    for (char c : s) escaped += c == '\n' ? std::string("\\n") : c == '\\' ? std::string("\\\\") : std::string(1, c);
    out += std::string(tag) + " " + escaped + "\n";
  };
  for (const auto& r : p.residual) field("residual", r);
  if (p.condition) field("condition", *p.condition);
  field("message", p.message);
  return out;
}

proof deserialize(const std::string& text) {
  proof p;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line.empty()) throw error("the proof's process sent nothing back");
  p.outcome = static_cast<proof::status>(std::stoi(line));
  while (std::getline(in, line)) {
    auto const space = line.find(' ');
    std::string const tag = line.substr(0, space);
    std::string value, raw = space == std::string::npos ? "" : line.substr(space + 1);
    for (std::size_t k = 0; k < raw.size(); ++k) {
      if (raw[k] == '\\' && k + 1 < raw.size()) {
        value += raw[k + 1] == 'n' ? '\n' : raw[k + 1];
        ++k;
      } else {
        value += raw[k];
      }
    }
    if (tag == "residual") p.residual.push_back(value);
    else if (tag == "condition") p.condition = value;
    else if (tag == "message") p.message = value;
  }
  return p;
}

}  // namespace mathc::proofs
