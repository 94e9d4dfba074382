// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/exact/condition.hpp"

#include "proofs/prove/definite.hpp"
#include "proofs/prove/roots.hpp"
#include "proofs/identity/sides.hpp"
#include "proofs/prove/variety.hpp"
#include "symbolic/certified.hpp"
#include "symbolic/symbolic_backend.hpp"

#include <algorithm>
#include <random>

namespace mathc::proofs {

using GiNaC::ex;

std::vector<ex> condition_equations(const identity& id) {
  if (!id.given_lhs) return {};
  sym::symbolic_backend backend;
  auto const s = *evaluate_condition(backend, id, [](const binding& b, std::size_t) {
    return sym::symbolic_input(b.name, b.kind);
  });
  std::vector<ex> out;
  for (std::size_t k = 0; k < s.first.size(); ++k)
    for (const ex& d : {s.first.elements[k].re - s.second.elements[k].re,
                        s.first.elements[k].im - s.second.elements[k].im}) {
      // A sum of squares is 0 where each square is (proofs/prove/definite.hpp): its points are those of the bases.
      if (std::optional<std::vector<ex>> const parts = vanishing_parts(d)) {
        out.insert(out.end(), parts->begin(), parts->end());
        continue;
      }
      ex const n = sym::without_zero_coefficients(GiNaC::numer(GiNaC::normal(d)));
      if (std::optional<std::vector<ex>> const parts = vanishing_parts(n)) {
        out.insert(out.end(), parts->begin(), parts->end());
      } else if (!n.is_zero()) {
        out.push_back(n);
      }
    }
  return out;
}

namespace {

/// samples_on(), and with `off_condition` samples(): the points need not be on the identity's `given` condition.
std::vector<exact_sample> sample(const identity& id, const std::vector<ex>& given, std::uint64_t seed,
                                 std::size_t count, int attempts, bool off_condition) {
  // An equation with an input outside its roots in which it is linear or quadratic is solved as it is (U = V/|V|);
  // one without is solved with its roots squared away, a weaker equation, and exact_at keeps the points that are
  // on the given one.
  std::vector<ex> const symbols = input_symbols(id);
  std::vector<ex> equations;
  for (const ex& g : given) {
    auto solvable = [&](const ex& s) { return g.is_polynomial(s) && g.degree(s) >= 1 && g.degree(s) <= 2; };
    if (std::any_of(symbols.begin(), symbols.end(), solvable)) {
      equations.push_back(g);
      continue;
    }
    root_set roots;
    std::optional<ex> const polynomial = roots.without_roots(roots.reduced_numerator(g));
    if (!polynomial) return {};
    equations.push_back(*polynomial);
  }
  // Equations linear in an input first: solving `a - b` before `a^2 + b^2 - 1` leaves a quadratic in one input,
  // the other order a root that no later equation is a polynomial in.
  auto linear = [&](const ex& g) {
    return std::any_of(symbols.begin(), symbols.end(), [&](const ex& s) { return g.is_polynomial(s) && g.degree(s) == 1; });
  };
  std::stable_sort(equations.begin(), equations.end(), [&](const ex& a, const ex& b) { return linear(a) && !linear(b); });
  std::vector<std::vector<ex>> const parts = equations.empty() ? std::vector<std::vector<ex>>{{}} : components(equations);
  std::mt19937_64 rng(seed);
  std::vector<exact_sample> out;
  // The symbolic work of all the attempts, in nodes given to normal() (proofs/prove/variety.hpp): about a second.
  std::size_t budget = 300000;
  for (const auto& part : parts) {
    std::vector<exact_sample> rational, other;
    for (int a = 0; a < attempts && rational.size() < count && budget > 0; ++a) {
      // Small integers first, as a person would try them; fifths, which keep a quadratic such as
      // sumsq(U) = 1 solvable; then larger integers, which avoid special positions.
      int const kind = a % 4;
      int const range = kind == 0 ? 3 : kind == 1 ? 4 : kind == 2 ? 20 : 1000;
      std::uniform_int_distribution<int> draw(-range, range);
      auto drawn = [&](const ex&) { return kind == 1 ? ex(GiNaC::numeric(draw(rng), 5)) : ex(draw(rng)); };
      std::optional<GiNaC::exmap> p = point_on(part, symbols, drawn, static_cast<unsigned>(rng()), &budget);
      // A set of a lower dimension (sumsq(U) = 0, Motzkin's polynomial = 0): univariate roots, with values
      // drawn from 0, 1, -1, 2, -2 mostly, as such sets lie on coordinate planes and at small integers. Finding
      // no root is cheap, so it is tried a few times.
      std::discrete_distribution<int> small({8, 3, 3, 1, 1, 1});
      for (int tries = 0; !p && kind == 0 && tries < 8; ++tries)
        p = point_by_roots(part, symbols, [&](const ex& s) {
          int const k = small(rng);
          return k == 5 ? drawn(s) : ex(k == 0 ? 0 : k == 1 ? 1 : k == 2 ? -1 : k == 3 ? 2 : -2);
        }, static_cast<unsigned>(rng()));
      if (!p) continue;
      bool const is_rational = is_rational_point(*p);
      if (!is_rational && other.size() >= count) continue;
      exact_result const value = exact_at(id, *p);
      if (!value.defined || (!value.on_condition && !off_condition)) continue;
      (is_rational ? rational : other).push_back({*p, value});
    }
    rational.insert(rational.end(), other.begin(), other.end());  // rational ones first
    if (rational.size() > count) rational.resize(count);
    for (auto& s : rational) out.push_back(std::move(s));
  }
  return out;
}

}  // namespace

std::vector<exact_sample> samples_on(const identity& id, const std::vector<ex>& given, std::uint64_t seed,
                                     std::size_t count, int attempts) {
  return sample(id, given, seed, count, attempts, false);
}

std::vector<exact_sample> samples(const identity& id, std::uint64_t seed, std::size_t count, int attempts) {
  return sample(id, {}, seed, count, attempts, true);
}

std::optional<GiNaC::exmap> project(const identity& id, const std::vector<ex>& equations, const point& p) {
  GiNaC::exmap from_trial;
  std::size_t k = 0;
  for (const auto& b : id.scope) {
    if (b->from != binding::source::input) continue;
    auto const v = sym::symbolic_input(b->name, b->kind);
    for (std::size_t c = 0; c < v.size(); ++c) {
      if (GiNaC::is_a<GiNaC::symbol>(v.elements[c].re)) from_trial[v.elements[c].re] = sym::from_numeric(p[k].components[c].real());
      if (GiNaC::is_a<GiNaC::symbol>(v.elements[c].im)) from_trial[v.elements[c].im] = sym::from_numeric(p[k].components[c].imag());
    }
    ++k;
  }
  return point_on(equations, input_symbols(id), [&](const ex& s) { return from_trial.at(s); });
}

}  // namespace mathc::proofs
