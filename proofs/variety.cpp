// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/variety.hpp"

#include "proofs/definite.hpp"

#include <algorithm>

namespace mathc::proofs {
namespace {

using GiNaC::ex;

std::size_t term_count(const ex& e) { return GiNaC::is_a<GiNaC::add>(e) ? e.nops() : 1; }

/// The symbols of `e` that are not roots, in a fixed order (GiNaC's own order changes between processes).
std::vector<ex> inputs_in(const ex& e, const root_set& roots) {
  std::vector<ex> out;
  for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::symbol>(*it) && !roots.is_root(*it) &&
        std::none_of(out.begin(), out.end(), [&](const ex& s) { return s.is_equal(*it); }))
      out.push_back(*it);
  std::sort(out.begin(), out.end(), [](const ex& a, const ex& b) {
    return GiNaC::ex_to<GiNaC::symbol>(a).get_name() < GiNaC::ex_to<GiNaC::symbol>(b).get_name();
  });
  return out;
}

/// The input to eliminate from h: linear with a constant coefficient, else linear with the smallest coefficient,
/// else of the lowest degree. Nullopt when h has no input in which it is a polynomial.
std::optional<ex> pivot(const ex& h, const root_set& roots) {
  std::optional<ex> best;
  std::pair<int, std::size_t> best_rank{0, 0};
  for (const ex& x : inputs_in(h, roots)) {
    if (!h.is_polynomial(x)) continue;
    int const d = h.degree(x);
    if (d < 1) continue;
    ex const lead = h.coeff(x, d);
    std::pair<int, std::size_t> const rank{d == 1 && GiNaC::is_a<GiNaC::numeric>(lead) ? 0 : d, term_count(lead)};
    if (!best || rank < best_rank) best = x, best_rank = rank;
  }
  return best;
}

class case_split {
 public:
  explicit case_split(int budget) : budget_(budget) {}

  bool holds(ex n, const std::vector<ex>& conditions, const root_set& roots) {
    if (--budget_ < 0) return false;
    n = roots.reduce(n);
    if (roots.vanishes(n)) return true;
    std::vector<ex> g;
    for (const ex& c : conditions) {
      ex const e = roots.reduce(c);
      if (e.is_zero()) continue;
      if (!roots.has_roots(e) && form_of(e) == sign_form::definite) return true;  // no real point here
      g.push_back(e);
    }
    if (g.empty()) return false;
    std::stable_sort(g.begin(), g.end(), [](const ex& a, const ex& b) { return term_count(a) < term_count(b); });

    std::vector<ex> const factors = irreducible_factors(g[0]);
    if (factors.size() > 1) {
      for (const ex& f : factors) {
        std::vector<ex> branch = g;
        branch[0] = f;
        if (!holds(n, branch, roots)) return false;
      }
      return true;
    }
    ex const h = factors.empty() ? g[0] : factors[0];
    std::vector<ex> const rest(g.begin() + 1, g.end());
    std::optional<ex> const x = pivot(h, roots);
    if (!x) return false;
    int const d = h.degree(*x);
    ex const lead = h.coeff(*x, d);

    if (d == 1) {
      // Where lead != 0: x = -c0/lead. Denominators are powers of lead, so numerators keep the zeros.
      ex const solution = -h.coeff(*x, 0) / lead;
      auto at = [&](const ex& e) { return GiNaC::numer(GiNaC::normal(e.subs(*x == solution))).expand(); };
      std::vector<ex> solved;
      for (const ex& e : rest) solved.push_back(at(e));
      if (!holds(at(n), solved, roots.substituted(*x, solution))) return false;
    } else {
      // Where lead != 0: lead^k*n = q*h + r, so n = 0 on h = 0 exactly where r = 0.
      ex const r = n.is_polynomial(*x) && n.degree(*x) >= d ? GiNaC::prem(n, h, *x).expand() : n;
      if (!roots.vanishes(r) && (rest.empty() || !holds(r, rest, roots))) return false;
    }
    if (GiNaC::is_a<GiNaC::numeric>(lead)) return true;
    // Where lead = 0: h = 0 becomes lead = 0 and h - lead*x^d = 0, each with fewer terms than h.
    std::vector<ex> degenerate = rest;
    degenerate.push_back(lead);
    degenerate.push_back((h - lead * GiNaC::pow(*x, d)).expand());
    return holds(n, degenerate, roots);
  }

 private:
  int budget_;
};

}  // namespace

std::vector<ex> irreducible_factors(const ex& g) {
  ex factored;
  try {
    factored = GiNaC::factor(g);
  } catch (const std::exception&) {
    return {g};
  }
  std::vector<ex> out;
  auto take = [&](ex f) {
    if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::numeric>(f.op(1))) f = f.op(0);
    if (GiNaC::is_a<GiNaC::numeric>(f)) return;
    f = f.expand();
    for (const auto& seen : out)
      if ((seen - f).expand().is_zero() || (seen + f).expand().is_zero()) return;
    out.push_back(f);
  };
  if (GiNaC::is_a<GiNaC::mul>(factored)) {
    for (std::size_t k = 0; k < factored.nops(); ++k) take(factored.op(k));
  } else {
    take(factored);
  }
  return out;
}

bool vanishes_on(const ex& n, const std::vector<ex>& conditions, const root_set& roots, int budget) {
  return case_split(budget).holds(n, conditions, roots);
}

std::vector<std::vector<ex>> components(const std::vector<ex>& conditions, std::size_t most) {
  std::vector<std::vector<ex>> out{{}};
  for (const ex& c : conditions) {
    if (c.expand().is_zero()) continue;
    std::vector<ex> const factors = irreducible_factors(c.expand());
    if (factors.empty()) return {};  // a non-zero constant: the set is empty
    std::vector<std::vector<ex>> next;
    for (const auto& partial : out)
      for (const ex& f : factors) {
        if (next.size() >= most) break;
        next.push_back(partial);
        next.back().push_back(f);
      }
    out = std::move(next);
  }
  return out;
}

std::optional<GiNaC::exmap> point_on(const std::vector<ex>& conditions, const std::vector<ex>& symbols,
                                     const std::function<ex(const ex&)>& draw) {
  GiNaC::exmap point;
  root_set const none;
  auto assigned = [&](const ex& s) { return point.count(s) > 0; };
  for (const ex& c : conditions) {
    ex const e = GiNaC::numer(GiNaC::normal(c.subs(point))).expand();
    if (e.is_zero()) continue;
    if (GiNaC::is_a<GiNaC::numeric>(e)) return std::nullopt;
    std::optional<ex> x;
    for (int wanted : {1, 2}) {
      for (const ex& s : inputs_in(e, none))
        if (!x && !assigned(s) && e.is_polynomial(s) && e.degree(s) == wanted) x = s;
    }
    if (!x) return std::nullopt;
    for (const ex& s : inputs_in(e, none))
      if (!s.is_equal(*x) && !assigned(s)) point[s] = draw(s);
    ex const univariate = e.subs(point).expand();
    ex const a = univariate.coeff(*x, 2), b = univariate.coeff(*x, 1), c0 = univariate.coeff(*x, 0);
    if (!GiNaC::is_a<GiNaC::numeric>(a) || !GiNaC::is_a<GiNaC::numeric>(b) || !GiNaC::is_a<GiNaC::numeric>(c0))
      return std::nullopt;
    if (!a.is_zero()) {
      GiNaC::numeric const disc = GiNaC::ex_to<GiNaC::numeric>(b * b - 4 * a * c0);
      if (disc.is_negative()) return std::nullopt;
      point[*x] = (-b + GiNaC::sqrt(GiNaC::ex(disc))) / (2 * a);  // ex: sqrt of a numeric is a float
    } else if (!b.is_zero()) {
      point[*x] = -c0 / b;
    } else {
      return std::nullopt;
    }
  }
  for (const ex& s : symbols)
    if (!assigned(s)) point[s] = draw(s);
  return point;
}

bool is_rational_point(const GiNaC::exmap& p) {
  for (const auto& [s, v] : p)
    if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_rational()) return false;
  return true;
}

}  // namespace mathc::proofs
