// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/prove/fraction.hpp"

#include "proofs/prove/polynomial.hpp"

#include <map>

namespace mathc::proofs {
namespace {

using GiNaC::ex;

/// The factors of a denominator, each an expanded polynomial, with their powers.
using factors = std::map<ex, int, GiNaC::ex_is_less>;

struct part {
  ex numerator;
  factors denominator;
};

/// Thrown where a denominator's factor is the zero polynomial.
struct nowhere_defined {};

/// A power with an integer exponent small enough that the powers of its factors stay ints; any other is an atom.
bool is_integer_power(const ex& e) {
  return GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1)) &&
         GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_integer() &&
         GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(e.op(1))) < 1024;
}

/// Puts `f^power` into the denominator: a number into the numerator's coefficient instead.
void divide_by(part& p, const ex& f, int power) {
  if (is_integer_power(f) && GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_pos_integer()) {
    divide_by(p, f.op(0), power * GiNaC::ex_to<GiNaC::numeric>(f.op(1)).to_int());
    return;
  }
  // Expanded when that is small, so that one polynomial written two ways is one factor, and a zero one is seen;
  // a large one is taken as it is written (a factor twice makes a larger numerator, never a wrong one).
  polynomial_expansion const x = expand_polynomial(f, 2000);
  ex const base = x.outcome == polynomial_expansion::status::expanded ? x.value : f;
  if (base.is_zero()) throw nowhere_defined{};
  if (GiNaC::is_a<GiNaC::numeric>(base)) {
    p.numerator = p.numerator / GiNaC::pow(base, power);
    return;
  }
  p.denominator[base] += power;
}

/// The parts of the nodes split so far, by node: a residual's tree shares its subexpressions (the components of
/// a product enter every component of the next one), and a walk without them would be exponential in its depth.
/// Each entry holds its node, as op() may make a node anew (a product's power): freed, its address could be another
/// node's.
struct split_nodes {
  std::map<const GiNaC::basic*, std::pair<ex, part>> known;
};

part split_node(const ex& e, split_nodes& seen);

part split(const ex& e, split_nodes& seen) {
  const GiNaC::basic* const node = &GiNaC::ex_to<GiNaC::basic>(e);
  if (auto const it = seen.known.find(node); it != seen.known.end()) return it->second.second;
  part p = split_node(e, seen);
  seen.known.emplace(node, std::make_pair(e, p));
  return p;
}

part split_node(const ex& e, split_nodes& seen) {
  if (GiNaC::is_a<GiNaC::add>(e)) {
    std::vector<part> terms;
    factors common;
    for (std::size_t k = 0; k < e.nops(); ++k) {
      terms.push_back(split(e.op(k), seen));
      for (const auto& [base, power] : terms.back().denominator) common[base] = std::max(common[base], power);
    }
    ex sum = 0;
    for (const part& t : terms) {
      ex term = t.numerator;
      for (const auto& [base, power] : common) {
        auto const own = t.denominator.find(base);
        int const missing = power - (own == t.denominator.end() ? 0 : own->second);
        if (missing > 0) term *= GiNaC::pow(base, missing);
      }
      sum += term;
    }
    return {sum, common};
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    part out{1, {}};
    for (std::size_t k = 0; k < e.nops(); ++k) {
      part const f = split(e.op(k), seen);
      out.numerator *= f.numerator;
      for (const auto& [base, power] : f.denominator) out.denominator[base] += power;
    }
    return out;
  }
  if (is_integer_power(e)) {
    int const k = GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_int();
    part const b = split(e.op(0), seen);
    part out{1, {}};
    if (k >= 0) {
      out.numerator = GiNaC::pow(b.numerator, k);
      for (const auto& [base, power] : b.denominator) out.denominator[base] = power * k;
      return out;
    }
    // (n/d)^-m = d^m / n^m: n's factors join the denominator.
    for (const auto& [base, power] : b.denominator) out.numerator *= GiNaC::pow(base, power * -k);
    if (GiNaC::is_a<GiNaC::mul>(b.numerator)) {
      for (std::size_t j = 0; j < b.numerator.nops(); ++j) divide_by(out, b.numerator.op(j), -k);
    } else {
      divide_by(out, b.numerator, -k);
    }
    return out;
  }
  // A number, a symbol, or an atom: a function, a power with another exponent.
  return {e, {}};
}

}  // namespace

std::optional<common_fraction> over_common_denominator(const ex& e) {
  try {
    split_nodes seen;
    part const p = split(e, seen);
    ex denominator = 1;
    for (const auto& [base, power] : p.denominator) denominator *= GiNaC::pow(base, power);
    return common_fraction{p.numerator, denominator};
  } catch (const nowhere_defined&) {
    return std::nullopt;
  }
}

}  // namespace mathc::proofs
