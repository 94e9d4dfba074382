// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/prove/variety.hpp"

#include "symbolic/certified.hpp"

#include "proofs/prove/definite.hpp"
#include "proofs/prove/polynomial.hpp"
#include "symbolic/print.hpp"
#include "symbolic/residual.hpp"
#include "symbolic/size.hpp"

#include <algorithm>
#include <ginac/hash_map.h>
#include <map>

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

/// The degree of the expanded polynomial `p` in each of its symbols, read in one pass over its terms (ex::degree
/// is a pass for each symbol).
std::map<ex, int, GiNaC::ex_is_less> degrees_of(const ex& p) {
  std::map<ex, int, GiNaC::ex_is_less> out;
  auto factor = [&](const ex& f) {
    if (GiNaC::is_a<GiNaC::symbol>(f)) {
      out[f] = std::max(out[f], 1);
    } else if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::symbol>(f.op(0))) {
      out[f.op(0)] = std::max(out[f.op(0)], GiNaC::ex_to<GiNaC::numeric>(f.op(1)).to_int());
    }
  };
  auto term = [&](const ex& t) {
    if (!GiNaC::is_a<GiNaC::mul>(t)) return factor(t);
    for (std::size_t k = 0; k < t.nops(); ++k) factor(t.op(k));
  };
  if (!GiNaC::is_a<GiNaC::add>(p)) return term(p), out;
  for (std::size_t k = 0; k < p.nops(); ++k) term(p.op(k));
  return out;
}

/// The inputs h can be solved for or reduced by, best first: linear with a constant coefficient, then linear with
/// the smallest coefficient, then of the lowest degree. Only inputs in which h is a polynomial.
std::vector<ex> pivots(const ex& h, const root_set& roots) {
  std::vector<std::pair<std::pair<int, std::size_t>, ex>> ranked;
  for (const ex& x : inputs_in(h, roots)) {
    if (!h.is_polynomial(x)) continue;
    int const d = h.degree(x);
    if (d < 1) continue;
    ex const lead = h.coeff(x, d);
    ranked.push_back({{d == 1 && GiNaC::is_a<GiNaC::numeric>(lead) ? 0 : d, term_count(lead)}, x});
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<ex> out;
  for (const auto& r : ranked) out.push_back(r.second);
  return out;
}

class case_split {
 public:
  explicit case_split(int budget) : budget_(budget) {}

  /// `nonzero`: polynomials known not to vanish on the set (the denominators of the sides and the condition: where
  /// one of them is 0, nothing is defined).
  bool holds(ex n, const std::vector<ex>& conditions, const std::vector<ex>& nonzero, const root_set& roots) {
    if (--budget_ < 0) return false;
    n = roots.reduce(n);
    if (roots.vanishes(n)) return true;
    std::vector<ex> g;
    for (const ex& c : conditions) {
      ex const e = roots.reduce(c);
      if (e.is_zero()) continue;
      if (!roots.has_roots(e) && form_of(e) == sign_form::definite) return true;  // no real point here
      if (!roots.has_roots(e)) {
        if (std::optional<std::vector<ex>> const parts = vanishing_parts(e)) {  // U1^2 + U2^2 = 0: U1 = U2 = 0
          g.insert(g.end(), parts->begin(), parts->end());
          continue;
        }
      }
      g.push_back(e);
    }
    if (g.empty()) return false;
    std::stable_sort(g.begin(), g.end(), [](const ex& a, const ex& b) { return term_count(a) < term_count(b); });

    std::vector<ex> const factors = irreducible_factors(g[0]);
    auto excluded = [&](const ex& f) {
      return std::any_of(nonzero.begin(), nonzero.end(), [&](const ex& z) {
        return GiNaC::is_a<GiNaC::numeric>(GiNaC::normal(f / z));
      });
    };
    if (factors.size() > 1) {
      for (const ex& f : factors) {
        if (excluded(f)) continue;  // where f = 0 nothing is defined
        std::vector<ex> branch = g;
        branch[0] = f;
        if (!holds(n, branch, nonzero, roots)) return false;
      }
      return true;
    }
    ex const h = factors.empty() ? g[0] : factors[0];
    if (excluded(h)) return true;
    std::vector<ex> const rest(g.begin() + 1, g.end());
    std::vector<ex> const candidates = pivots(h, roots);
    // A root t in which h = a*t + b is linear is solved for as an input is: where a != 0, t = -b/a
    // (`given k == abs(k)` makes sqrt(k^2) k), and where a = 0, a = b = 0 is a case of its own.
    auto by_root = [&]() {
      std::optional<ex> const t = roots.linear_root(h);
      if (!t) return false;
      ex const lead = h.coeff(*t, 1), solution = -h.coeff(*t, 0) / lead;
      auto at = [&](const ex& e) { return GiNaC::numer(GiNaC::normal(roots.reduce(e).subs(*t == solution))).expand(); };
      std::vector<ex> solved;
      for (const ex& e : rest) solved.push_back(at(e));
      if (!holds(at(n), solved, nonzero, roots)) return false;
      if (GiNaC::is_a<GiNaC::numeric>(lead)) return true;
      std::vector<ex> degenerate = rest;
      degenerate.push_back(lead);
      degenerate.push_back(h.coeff(*t, 0));
      return holds(n, degenerate, nonzero, roots);
    };
    if (candidates.empty() && roots.has_roots(h)) {
      if (by_root()) return true;
      // Only roots to solve for: their square, whose zeros include h's, is a weaker condition, so what holds on
      // it holds on h = 0.
      std::optional<ex> const squared = roots.without_roots(h);
      if (!squared || squared->is_equal(h)) return false;
      std::vector<ex> weaker = g;
      weaker[0] = *squared;
      return holds(n, weaker, nonzero, roots);
    }
    for (const ex& x : candidates) {
      int const d = h.degree(x);
      ex const lead = h.coeff(x, d);
      if (d == 1) {
        // Where lead != 0: x = -c0/lead. Denominators are powers of lead, so numerators keep the zeros.
        ex const solution = -h.coeff(x, 0) / lead;
        std::optional<root_set> const solved_roots = roots.substituted(x, solution);
        if (!solved_roots) continue;  // x is under a root and its solution has one: another input, if any
        auto at = [&](const ex& e) { return GiNaC::numer(GiNaC::normal(e.subs(x == solution))).expand(); };
        std::vector<ex> solved, solved_nonzero;
        for (const ex& e : rest) solved.push_back(at(e));
        for (const ex& z : nonzero)
          for (const ex& f : irreducible_factors(at(z))) solved_nonzero.push_back(f);
        if (!holds(at(n), solved, solved_nonzero, *solved_roots)) return false;
      } else {
        // Where lead != 0: lead^k*n = q*h + r, so n = 0 on h = 0 exactly where r = 0.
        ex const r = n.is_polynomial(x) && n.degree(x) >= d ? GiNaC::prem(n, h, x).expand() : n;
        if (!roots.vanishes(r) && (rest.empty() || !holds(r, rest, nonzero, roots))) return false;
      }
      if (GiNaC::is_a<GiNaC::numeric>(lead)) return true;
      // Where lead = 0: h = 0 becomes lead = 0 and h - lead*x^d = 0, each with fewer terms than h.
      std::vector<ex> degenerate = rest;
      degenerate.push_back(lead);
      degenerate.push_back((h - lead * GiNaC::pow(x, d)).expand());
      return holds(n, degenerate, nonzero, roots);
    }
    return roots.has_roots(h) && by_root();  // every input under a root that its solution has: the root instead
  }

 private:
  int budget_;
};

/// The factors of `g` as irreducible_factors gives them, computed.
std::vector<ex> factors_of(const ex& g) {
  ex factored;
  if (auto const factors = polynomial_factors(g)) {
    GiNaC::exvector bases;
    for (const auto& [f, multiplicity] : *factors) bases.push_back(f);
    factored = GiNaC::dynallocate<GiNaC::mul>(std::move(bases));
  } else {
    try {
      factored = GiNaC::factor(g);  // GiNaC's, for what FLINT does not take: roots of constants, functions
    } catch (const std::exception&) {
      return {g};
    }
  }
  std::vector<ex> out;
  auto text = [](const ex& e) { return sym::print(e, sym::print_style::text, {}); };
  auto take = [&](ex f) {
    if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::numeric>(f.op(1))) f = f.op(0);
    if (GiNaC::is_a<GiNaC::numeric>(f)) return;
    f = f.expand();
    // Of f and -f, the one whose text comes first: the sign a factoring gives depends on the order of the symbols
    // inside it, which changes from one process to the next.
    if (text(-f) < text(f)) f = (-f).expand();
    for (const auto& seen : out)
      if ((seen - f).expand().is_zero() || (seen + f).expand().is_zero()) return;
    out.push_back(f);
  };
  if (GiNaC::is_a<GiNaC::mul>(factored)) {
    for (std::size_t k = 0; k < factored.nops(); ++k) take(factored.op(k));
  } else {
    take(factored);
  }
  // GiNaC orders factors by hashes that change from one process to the next: by their text, so that the case
  // splits and the points drawn, and with them the reports, are the same in every run.
  std::sort(out.begin(), out.end(), [&](const ex& a, const ex& b) { return text(a) < text(b); });
  return out;
}

}  // namespace

namespace {

// Factoring is the dearest step of a condition, and the same polynomial is factored again for every point drawn on
// it and every branch of a split: a pure function, so its answers are kept (per thread, a bounded number).
thread_local std::map<ex, std::vector<ex>, GiNaC::ex_is_less> known_factors;

}  // namespace

std::vector<ex> irreducible_factors(const ex& g) {
  if (auto const it = known_factors.find(g); it != known_factors.end()) return it->second;
  if (known_factors.size() >= 1024) known_factors.clear();
  return known_factors[g] = factors_of(g);
}

void forget_factors() { known_factors.clear(); }

bool vanishes_on(const ex& n, const std::vector<ex>& conditions, const std::vector<ex>& nonzero, const root_set& roots,
                 int budget) {
  std::vector<ex> factors;
  for (const ex& z : nonzero)
    for (const ex& f : irreducible_factors(z.expand())) factors.push_back(f);
  return case_split(budget).holds(n, conditions, factors, roots);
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

namespace {

/// The size past which point_on() does not normal() a substituted condition: 50,000 nodes, about 0.15 s.
constexpr std::size_t max_normal_nodes = 50000;

/// numer(normal(e)), remembered for the last few `e`: samples_on() tries many points of one condition, and each
/// attempt that makes the same choice of symbols substitutes the same solutions again (one condition of the fuzzer
/// took 120 normal()s, 9 s, for 15 distinct results).
ex normal_numerator(const ex& e) {
  thread_local GiNaC::exhashmap<ex> memo;
  if (auto const it = memo.find(e); it != memo.end()) return it->second;
  ex const n = GiNaC::numer(GiNaC::normal(e));
  if (memo.size() >= 32) memo.clear();  // bounded: the expressions can be tens of thousands of nodes each
  memo.emplace(e, n);
  return n;
}

}  // namespace

std::optional<GiNaC::exmap> point_on(const std::vector<ex>& conditions, const std::vector<ex>& symbols,
                                     const std::function<ex(const ex&)>& draw, unsigned pick, std::size_t* budget) {
  // Each condition, with the earlier ones' solutions put in, is solved for one more symbol, a*x^2 + b*x + c = 0
  // with a, b, c in the symbols not solved yet; then those are drawn and the solutions evaluated, last first.
  struct step {
    ex x, a, b, c, solution;
    bool other_root;
  };
  std::vector<step> steps;
  root_set const none;
  auto solved = [&](const ex& s) {
    return std::any_of(steps.begin(), steps.end(), [&](const step& t) { return t.x.is_equal(s); });
  };
  for (const ex& condition : conditions) {
    pick = pick * 1103515245u + 12345u;  // each condition its own choices
    ex e = condition;
    for (const step& t : steps) e = e.subs(t.x == t.solution);
    // A polynomial already (a condition as given, before any substitution) needs no normal(). One that the
    // earlier solutions have made huge is given up for this choice of symbols: normal()'s gcds grow faster than
    // its size (98,000 nodes took 0.3 s, and a condition of three such choices 9 s in all), and another
    // attempt chooses again.
    if (!e.info(GiNaC::info_flags::rational_polynomial)) {
      std::size_t const size = sym::nodes_up_to(e, max_normal_nodes);
      if (size > max_normal_nodes) return std::nullopt;
      if (budget) {
        if (*budget < size) {
          *budget = 0;
          return std::nullopt;
        }
        *budget -= size;
      }
      e = normal_numerator(e);
    }
    e = e.expand();
    if (e.is_zero()) continue;
    if (GiNaC::is_a<GiNaC::numeric>(e)) return std::nullopt;
    // It may factor (2*U0*a*b + a^2*b^2): one factor, as `pick` says, so that each branch is reached.
    if (std::vector<ex> const factors = irreducible_factors(e); factors.size() > 1)
      e = factors[(pick >> 8) % factors.size()];
    // A symbol in which e is linear, else quadratic; which of them, as `pick` says, so that points where the first
    // one's coefficient is 0 are drawn too.
    bool const polynomial = e.info(GiNaC::info_flags::rational_polynomial);
    std::map<ex, int, GiNaC::ex_is_less> const all = polynomial ? degrees_of(e) : std::map<ex, int, GiNaC::ex_is_less>{};
    std::vector<std::pair<ex, int>> degrees;  // of the symbols not solved yet in which e is a polynomial
    for (const ex& s : inputs_in(e, none))
      if (!solved(s) && (polynomial || e.is_polynomial(s))) degrees.emplace_back(s, polynomial ? all.at(s) : e.degree(s));
    std::optional<ex> x;
    for (int wanted : {1, 2}) {
      std::vector<ex> candidates;
      for (const auto& [s, d] : degrees)
        if (d == wanted) candidates.push_back(s);
      if (!x && !candidates.empty()) x = candidates[(pick >> 4) % candidates.size()];
    }
    if (!x) return std::nullopt;
    step t{*x, e.coeff(*x, 2), e.coeff(*x, 1), e.coeff(*x, 0), 0, ((pick >> 16) % 2) != 0};
    ex const root = GiNaC::sqrt(t.b * t.b - 4 * t.a * t.c);
    t.solution = t.a.is_zero() ? -t.c / t.b : (-t.b + (t.other_root ? -root : root)) / (2 * t.a);
    steps.push_back(t);
  }
  GiNaC::exmap point;
  for (const ex& s : symbols)
    if (!solved(s)) point[s] = draw(s);
  for (auto it = steps.rbegin(); it != steps.rend(); ++it) {
    ex const a = it->a.subs(point), b = it->b.subs(point), c = it->c.subs(point);
    // The coefficients are real numbers now, exact ones such as sqrt(5) among them; their signs are decided
    // exactly (sym::sign_of), so a point is never complex.
    std::optional<int> const sa = sym::sign_of(a), sb = sym::sign_of(b), sc = sym::sign_of(c);
    if (!sa || !sb || !sc) return std::nullopt;
    if (*sa != 0) {
      ex const disc = (b * b - 4 * a * c).expand();
      std::optional<int> const sd = sym::sign_of(disc);
      if (!sd || *sd < 0) return std::nullopt;
      ex const root = GiNaC::sqrt(disc);
      point[it->x] = GiNaC::normal((-b + (it->other_root ? -root : root)) / (2 * a));
    } else if (*sb != 0 && it->a.is_zero()) {
      point[it->x] = GiNaC::normal(-c / b);
    } else {
      return std::nullopt;  // the drawn values make the equation degenerate; another draw will do
    }
  }
  return point;
}

namespace {

/// The real roots of the factors of `u` of degree 1 and 2, and of the form a*x^d + c, `u` a polynomial in `x`
/// alone with exact coefficients; signs certified (symbolic/certified.hpp).
std::vector<ex> real_roots(const ex& u, const ex& x) {
  std::vector<ex> out;
  for (const ex& f : irreducible_factors(u)) {
    if (!f.is_polynomial(x)) continue;
    int const d = f.degree(x);
    ex const a = f.coeff(x, 2), b = f.coeff(x, 1), c = f.coeff(x, 0);
    if (d == 1) {
      if (sym::sign_of(b).value_or(0) != 0) out.push_back(GiNaC::normal(-c / b));
    } else if (d == 2 && sym::sign_of(a).value_or(0) != 0) {
      ex const disc = (b * b - 4 * a * c).expand();
      std::optional<int> const sd = sym::sign_of(disc);
      if (!sd || *sd < 0) continue;
      for (int sign : {1, -1}) out.push_back(GiNaC::normal((-b + sign * GiNaC::sqrt(disc)) / (2 * a)));
      if (*sd == 0) out.pop_back();
    } else if (d >= 3 && (f - f.coeff(x, d) * GiNaC::pow(x, d) - f.coeff(x, 0)).expand().is_zero()) {
      // a*x^d + c: the real d-th roots of -c/a (k^3 = 2 at 2^(1/3)).
      ex const r = GiNaC::normal(-f.coeff(x, 0) / f.coeff(x, d));
      std::optional<int> const sr = sym::sign_of(r);
      if (!sr) continue;
      ex const root = GiNaC::pow(*sr < 0 ? ex(-r) : r, GiNaC::numeric(1, d));
      if (d % 2 == 1) out.push_back(*sr < 0 ? ex(-root) : root);
      else if (*sr > 0) out.insert(out.end(), {root, -root});
      else if (*sr == 0) out.push_back(0);
    }
  }
  return out;
}

}  // namespace

std::optional<GiNaC::exmap> point_by_roots(const std::vector<ex>& conditions, const std::vector<ex>& symbols,
                                           const std::function<ex(const ex&)>& draw, unsigned pick) {
  root_set const none;
  GiNaC::exmap point;
  std::vector<ex> pending = conditions;
  while (!pending.empty()) {
    // The condition with the fewest unknowns left: `U(3) == -1` before `U(1)^2 == U(3)*U(2)^2`.
    std::size_t best = 0, fewest = SIZE_MAX;
    std::vector<ex> unknowns;
    for (std::size_t k = 0; k < pending.size(); ++k) {
      std::vector<ex> left;
      for (const ex& s : inputs_in(pending[k].subs(point), none))
        if (!point.count(s)) left.push_back(s);
      if (left.size() < fewest) fewest = left.size(), best = k, unknowns = left;
    }
    ex e = pending[best].subs(point);
    pending.erase(pending.begin() + static_cast<std::ptrdiff_t>(best));
    if (!e.info(GiNaC::info_flags::rational_polynomial)) e = GiNaC::numer(GiNaC::normal(e));
    e = e.expand();
    if (unknowns.empty()) {
      if (sym::is_zero_constant(e) != true) return std::nullopt;  // the drawn values miss this condition
      continue;
    }
    pick = pick * 1103515245u + 12345u;
    ex const x = unknowns[(pick >> 4) % unknowns.size()];
    if (!e.is_polynomial(x)) return std::nullopt;
    for (const ex& s : unknowns)
      if (!s.is_equal(x)) point[s] = draw(s);
    std::vector<ex> const roots = real_roots(e.subs(point).expand(), x);
    if (roots.empty()) return std::nullopt;
    point[x] = roots[(pick >> 12) % roots.size()];
  }
  for (const ex& s : symbols)
    if (!point.count(s)) point[s] = draw(s);
  return point;
}

bool is_rational_point(const GiNaC::exmap& p) {
  for (const auto& [s, v] : p)
    if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_rational()) return false;
  return true;
}

}  // namespace mathc::proofs
