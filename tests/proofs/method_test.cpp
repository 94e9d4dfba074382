// SPDX-License-Identifier: GPL-2.0-or-later
// tests/proofs/method_test.cpp: the prover's methods one at a time, on polynomials whose answers can be checked by
// hand: definiteness (proofs/prove/definite.hpp), roots and their signs (proofs/prove/roots.hpp), case splits over a condition
// and exact points on it (proofs/prove/variety.hpp).
#include "proofs/prove/definite.hpp"
#include "proofs/prove/fraction.hpp"
#include "proofs/prove/polynomial.hpp"
#include "proofs/prove/roots.hpp"
#include "proofs/prove/variety.hpp"
#include "symbolic/residual.hpp"

#include <catch2/catch.hpp>

#include <functional>
#include <random>
#include <sstream>

using namespace mathc::proofs;
using GiNaC::ex;
using GiNaC::pow;
using GiNaC::symbol;

namespace {

symbol const x("x"), y("y"), z("z"), w("w");

struct form_case {
  ex f;
  sign_form form;
};

}  // namespace

TEST_CASE("definiteness from the terms of a polynomial", "[proofs][definite]") {
  std::vector<form_case> const cases{
      {x * x + y * y + 1, sign_form::definite},        // never 0
      {-x * x - 2 * pow(y, 4) - 3, sign_form::definite},  // its negation: never 0 either
      {ex(7), sign_form::definite},
      {ex(-1), sign_form::definite},
      {x * x + y * y, sign_form::semidefinite},  // 0 only where x = y = 0
      {-x * x - y * y, sign_form::semidefinite},  // the same with either sign
      {pow(x, 2) * pow(y, 2) + pow(z, 4), sign_form::semidefinite},
      {x * x + y * y - 1, sign_form::indefinite},  // the unit circle: a real condition
      {-x * x - y * y + 1, sign_form::indefinite},
      {x * x - y * y, sign_form::indefinite},
      {x * x + y, sign_form::indefinite},
      {x * x - 2 * x + 2, sign_form::definite},  // (x-1)^2 + 1: a quadratic with a negative discriminant
      {x * x + x + 1, sign_form::definite},
      {x * x - 2 * x + 1, sign_form::indefinite},  // (x-1)^2: a double zero
      {x * x - 2 * x * y + 2 * y * y + 1, sign_form::indefinite},  // (x-y)^2 + y^2 + 1, but its terms do not show it
      {ex(0), sign_form::indefinite},
      {x, sign_form::indefinite},
  };
  for (const auto& c : cases) {
    CAPTURE(c.f);
    CHECK(form_of(c.f) == c.form);
  }
}

TEST_CASE("roots: principal roots are non-negative, and that decides identities of roots", "[proofs][roots]") {
  root_set roots;
  // sqrt(x^2*y^2 + 1)... kept general: three roots of squares' sums.
  ex const f = x * x + 1, g = y * y + 1;
  ex const e = GiNaC::sqrt(f * g) - GiNaC::sqrt(f) * GiNaC::sqrt(g);
  ex const n = roots.reduced_numerator(e);
  REQUIRE(roots.roots().size() == 3);
  CHECK_FALSE(n.is_zero());    // t0 - t1*t2 is not 0 as a polynomial
  CHECK(roots.vanishes(n));    // but is, as t0 >= 0, t1*t2 >= 0 and t0^2 = t1^2*t2^2

  SECTION("a difference of roots with opposite signs is not 0") {
    root_set r;
    ex const m = r.reduced_numerator(GiNaC::sqrt(f * g) + GiNaC::sqrt(f) * GiNaC::sqrt(g));
    CHECK_FALSE(r.vanishes(m));  // t0 + t1*t2 = 0 only where both are 0, which f, g > 0 never are
  }
  SECTION("the squares agreeing is not enough when the signs are unknown") {
    root_set r;
    // sqrt(x^2) - x: its square vanishes, but sqrt(x^2) = |x|, which is -x for x < 0.
    ex const m = r.reduced_numerator(GiNaC::sqrt(x * x) - x);
    CHECK_FALSE(r.vanishes(m));
  }
  SECTION("nonnegative: roots, even powers, positive coefficients, and products of them") {
    root_set r;
    ex const t = r.reduced_numerator(GiNaC::sqrt(f));
    CHECK(r.nonnegative(t));
    CHECK(r.nonnegative(3 * t * x * x + pow(y, 4)));
    CHECK(r.nonnegative(pow(x - y, 2) * t));  // a factor squared
    CHECK_FALSE(r.nonnegative(-t));
    CHECK_FALSE(r.nonnegative(x * t));
    CHECK_FALSE(r.nonnegative(x * x - 1));
  }
  SECTION("a solution with a root is not put into that root's radicand") {
    root_set r;
    ex const t = r.reduced_numerator(GiNaC::sqrt(x * x + 1));
    CHECK(r.substituted(x, t - 1) == std::nullopt);  // sqrt((t-1)^2 + 1) would not say what t is
    CHECK(r.substituted(y, t - 1));                  // y is under no root
    REQUIRE(r.substituted(x, y + 1));
    CHECK(GiNaC::normal(r.substituted(x, y + 1)->roots()[0].radicand - (pow(y + 1, 2) + 1)).is_zero());
  }
  SECTION("a root replaced before a substitution is not reused after it") {
    root_set r;
    ex const t = r.reduced_numerator(GiNaC::sqrt(x * x + 1));
    CHECK(r.reduced_numerator(GiNaC::sqrt(x * x + 1)).is_equal(t));  // the same root, and the same answer
    auto s = r.substituted(x, y + 1);
    REQUIRE(s);
    // In s, t is sqrt((y + 1)^2 + 1): sqrt(x^2 + 1) is another root, whatever r had replaced it by.
    ex const u = s->reduced_numerator(GiNaC::sqrt(x * x + 1));
    CHECK_FALSE(u.is_equal(t));
    CHECK(s->roots().size() == 2);
  }
  SECTION("roots squared away: a weaker condition, free of roots") {
    root_set r;
    // k - sqrt(k) - 2 = 0 squares to k = (k - 2)^2, whose zeros 1 and 4 include the one solution, 4.
    ex const n = r.reduced_numerator(x - GiNaC::sqrt(x) - 2);
    auto const squared = r.without_roots(n);
    REQUIRE(squared);
    CHECK(GiNaC::normal(*squared / ((x - 1) * (x - 4))).info(GiNaC::info_flags::rational));
  }
  SECTION("t^2 is reduced to its radicand") {
    root_set r;
    ex const m = r.reduced_numerator(pow(GiNaC::sqrt(f), 2) - f);
    CHECK(m.is_zero());
  }
}

TEST_CASE("irreducible factors, asked twice, are the same and are each polynomial's own", "[proofs][variety]") {
  // The answers are kept: a second call, and a call on a polynomial that differs by a coefficient, must not
  // return another polynomial's factors.
  auto text = [](const std::vector<ex>& fs) {
    std::ostringstream out;
    for (const ex& f : fs) out << f << ";";
    return out.str();
  };
  std::string const first = text(irreducible_factors((x * x - y * y).expand()));
  CHECK(irreducible_factors((x * x - y * y).expand()).size() == 2);
  CHECK(text(irreducible_factors((x * x - y * y).expand())) == first);
  std::vector<ex> const other = irreducible_factors((x * x - 4 * y * y).expand());
  REQUIRE(other.size() == 2);
  ex const product = GiNaC::expand(other[0] * other[1]);
  CHECK((GiNaC::expand(product - (x * x - 4 * y * y)).is_zero() || GiNaC::expand(product + (x * x - 4 * y * y)).is_zero()));
  CHECK(irreducible_factors((x * x + y * y).expand()).size() == 1);
}

TEST_CASE("case splits decide a polynomial on a condition's real zero set", "[proofs][variety]") {
  root_set const none;
  SECTION("a product condition is a split: both factors must do") {
    // x*y = 0: x vanishes on the x = 0 branch only; x*y vanishes on both.
    CHECK_FALSE(vanishes_on(x, {x * y}, {}, none));
    CHECK(vanishes_on(x * y * z, {x * y}, {}, none));
    CHECK(vanishes_on(x * z + y * z, {(x + y) * w}, {}, none) == false);
    CHECK(vanishes_on((x + y) * w * z, {(x + y) * w}, {}, none));
  }
  SECTION("solving for a variable keeps the branch where its coefficient is 0") {
    // y*x + z = 0 with n = x*y + z: solved x = -z/y, n = 0 there; where y = 0 the condition says z = 0, and n = 0.
    CHECK(vanishes_on(x * y + z, {y * x + z}, {}, none));
    // n = x + z/y has numerator x*y + z, but take n = x*y*y + z*y: fine on both branches.
    CHECK(vanishes_on(x * y * y + z * y, {y * x + z}, {}, none));
    // n = x*z: on y*x + z = 0 with y = 0, z = 0 and n = 0; with y != 0, x*z = -z^2/y, not 0.
    CHECK_FALSE(vanishes_on(x * z, {y * x + z}, {}, none));
    // n = z: where y = 0 the condition forces z = 0, but elsewhere z = -x*y is not 0.
    CHECK_FALSE(vanishes_on(z, {y * x + z}, {}, none));
    // n = x: the branch y = z = 0 leaves x free, so x does not vanish on the set, though x*y + z = 0, x = 0 is
    // a line of it. This is the defect where the solved branch alone said `proved`.
    CHECK_FALSE(vanishes_on(x, {y * x}, {}, none));
  }
  SECTION("a quadratic condition reduces by pseudo-division") {
    CHECK(vanishes_on(x * x + y * y - 1 + 0 * z, {x * x + y * y - 1}, {}, none));
    CHECK(vanishes_on(pow(x, 4) - pow(1 - y * y, 2), {x * x + y * y - 1}, {}, none));
    CHECK_FALSE(vanishes_on(x - 1, {x * x + y * y - 1}, {}, none));
  }
  SECTION("several conditions hold together") {
    CHECK(vanishes_on(x + y, {x - z, y + z}, {}, none));
    CHECK_FALSE(vanishes_on(x + y, {x - z}, {}, none));
  }
  SECTION("where a denominator vanishes, nothing is defined: that branch is left out") {
    CHECK(vanishes_on(x, {x * y}, {y}, none));
    CHECK(vanishes_on(x, {y * x + z}, {y}, none) == false);  // y != 0 leaves x = -z/y, not 0
    CHECK(vanishes_on(x * y + z, {y * x + z}, {2 * y}, none));
  }
  SECTION("a condition without real points leaves nothing to prove") {
    CHECK(vanishes_on(x, {x * x + y * y + 1}, {}, none));
  }
}

TEST_CASE("exact points on a condition", "[proofs][variety]") {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> draw(-5, 5);
  auto random = [&](const ex&) { return ex(draw(rng)); };
  std::vector<ex> const symbols{x, y, z};
  SECTION("a linear condition is solved rationally") {
    for (int k = 0; k < 20; ++k) {
      auto const p = point_on({2 * x * y + z - 1}, symbols, random);
      if (!p) continue;
      CHECK(is_rational_point(*p));
      CHECK((2 * x * y + z - 1).subs(*p).is_zero());
    }
  }
  SECTION("a quadratic one with an exact root") {
    int found = 0;
    for (int k = 0; k < 40; ++k) {
      auto const p = point_on({x * x + y * y + z * z - 30}, symbols, random);
      if (!p) continue;
      ++found;
      CHECK(GiNaC::normal((x * x + y * y + z * z - 30).subs(*p)).is_zero());
    }
    CHECK(found > 0);
  }
  SECTION("no point on a constant, nor where the condition has no real solution") {
    CHECK_FALSE(point_on({ex(1)}, symbols, random));
    CHECK_FALSE(point_on({x * x + 1}, symbols, random));
  }
  SECTION("components: one factor of each condition") {
    CHECK(components({x * y, z}).size() == 2);
    CHECK(components({ex(3)}).empty());
  }
}

TEST_CASE("signs of constants: certified (symbolic/certified.hpp)", "[proofs][exact]") {
  using mathc::sym::sign_of;
  CHECK(sign_of(GiNaC::numeric(-1, 10)) == -1);
  CHECK(sign_of(-pow(GiNaC::numeric(10), -400)) == -1);  // no underflow to -0.0
  CHECK(sign_of(GiNaC::sqrt(ex(2)) - GiNaC::numeric(14142, 10000)) == 1);
  CHECK(sign_of(ex(0)) == 0);
  // 0, though normal() does not see it: shown 0 exactly (Calcium), never read from the rounding of a cancellation.
  CHECK(sign_of(GiNaC::sqrt(ex(8)) / 2 - GiNaC::sqrt(ex(2))) == 0);
  CHECK(sign_of(pow(GiNaC::numeric(10), 45) * (pow(GiNaC::cos(ex(2)), 2) + pow(GiNaC::sin(ex(2)), 2) - 1)) == 0);
  CHECK(sign_of(pow(GiNaC::numeric(10), -130) * GiNaC::sqrt(ex(2))) == 1);  // small, and not 0
  CHECK_FALSE(sign_of(x + 1));  // not a constant
}

TEST_CASE("a common denominator without gcds: the same rational function, 0 only where it is 0",
          "[proofs][fraction]") {
  auto value_at = [](const ex& e) { return GiNaC::evalf(e.subs(GiNaC::lst{x == 3, y == -5, z == 7})); };
  auto same_function = [&](const ex& e) {
    auto const f = over_common_denominator(e);
    REQUIRE(f);
    return GiNaC::abs(value_at(f->numerator / f->denominator) - value_at(e)) < 1e-12;
  };
  SECTION("fractions that cancel have the numerator 0") {
    CHECK(over_common_denominator(x / (x + 1) + 1 / (x + 1) - 1)->numerator.expand().is_zero());
    CHECK(over_common_denominator(1 / (1 + 1 / x) - x / (x + 1))->numerator.expand().is_zero());
    CHECK(over_common_denominator(pow(x + y, -2) * (x + y) - 1 / (x + y))->numerator.expand().is_zero());
    CHECK(over_common_denominator(GiNaC::sin(x) / (x * x) - GiNaC::sin(x) * pow(x, -2))->numerator.expand().is_zero());
  }
  SECTION("fractions that do not cancel do not have it, and are the same function") {
    for (const ex& e : {1 / x - 1 / y, x / (x + 1) - 1, 1 / (1 + 1 / x) - 1, (x + y) / (x - y) + z / pow(x - y, 3),
                        pow(1 / (x + 1) - 1 / (y + 1), -2), GiNaC::sin(x / (y + 1)) / (x + 1) - 1}) {
      CAPTURE(e);
      CHECK_FALSE(over_common_denominator(e)->numerator.expand().is_zero());
      CHECK(same_function(e));
    }
  }
  SECTION("a denominator that is the zero polynomial is nowhere defined") {
    ex const zero = pow(x + 1, 2) - x * x - 2 * x - 1;  // GiNaC leaves it unexpanded
    CHECK(over_common_denominator(1 / zero) == std::nullopt);
    CHECK(over_common_denominator(x + y / (zero * x)) == std::nullopt);
  }
}

TEST_CASE("FLINT's gcd and factors agree with GiNaC's, and come back as the same polynomials",
          "[proofs][polynomial]") {
  // Equal up to a non-zero constant factor.
  auto proportional = [](const ex& a, const ex& b) {
    ex const q = GiNaC::normal(a / b);
    return GiNaC::is_a<GiNaC::numeric>(q) && !q.is_zero();
  };
  std::mt19937 random(7);
  auto small = [&] { return static_cast<int>(random() % 7) - 3; };
  auto random_polynomial = [&] {
    ex p = 0;
    for (int term = 0; term < 4; ++term)
      p += GiNaC::numeric(small(), 1 + static_cast<int>(random() % 3)) * pow(x, random() % 3) * pow(y, random() % 2) *
           pow(z, random() % 2);
    return p.expand();
  };
  for (int round = 0; round < 40; ++round) {
    ex const a = random_polynomial(), b = random_polynomial(), c = random_polynomial();
    CAPTURE(a, b, c);
    ex const ab = (a * b).expand(), ac = (a * c).expand();
    if (ab.is_zero() || ac.is_zero()) continue;
    auto const g = polynomial_gcd(ab, ac);
    REQUIRE(g);
    CHECK(proportional(*g, GiNaC::gcd(ab, ac)));
    auto const factors = polynomial_factors(ab);
    REQUIRE(factors);
    ex product = 1;
    for (const auto& [f, m] : *factors) product *= pow(f, m);
    CHECK(proportional(product.expand(), ab));
  }
  SECTION("the factors of a product, with multiplicities") {
    auto const fs = polynomial_factors((pow(x - y, 2) * (x + 2 * y) * (x * x + 1) * 6).expand());
    REQUIRE(fs);
    REQUIRE(fs->size() == 3);
    int total = 0;
    for (const auto& [f, m] : *fs) total += m * f.degree(x);
    CHECK(total == 5);
  }
  SECTION("coefficients past 64 bits, and fractions, come back whole") {
    GiNaC::numeric const big("123456789012345678901234567890");
    auto const fs = polynomial_factors((x - big) * (y + GiNaC::numeric(1, 3)));
    REQUIRE(fs);
    REQUIRE(fs->size() == 2);
    CHECK((proportional((*fs)[0].first * (*fs)[1].first, ((x - big) * (3 * y + 1)).expand())));
  }
  SECTION("what is not a polynomial with rational coefficients is left to GiNaC") {
    CHECK(polynomial_factors(GiNaC::sin(x) * y) == std::nullopt);
    CHECK(polynomial_factors(GiNaC::sqrt(x) + 1) == std::nullopt);
    CHECK(polynomial_factors(GiNaC::I * x + 1) == std::nullopt);
    CHECK(polynomial_gcd(1 / x, x) == std::nullopt);
    CHECK(polynomial_factors(ex(12))->empty());
  }
}

TEST_CASE("FLINT's expansion: GiNaC's answer, each shared node once, stopped past its budget",
          "[proofs][polynomial]") {
  using status = polynomial_expansion::status;
  std::mt19937 random(11);
  auto pick = [&](int n) { return static_cast<int>(random() % static_cast<unsigned>(n)); };
  // Random unexpanded trees of sums, products and small powers, with rational coefficients.
  std::function<ex(int)> tree = [&](int depth) -> ex {
    if (depth == 0 || pick(4) == 0) {
      ex const leaves[] = {x, y, z, GiNaC::numeric(pick(7) - 3, 1 + pick(3))};
      return leaves[pick(4)];
    }
    switch (pick(3)) {
      case 0: return tree(depth - 1) + tree(depth - 1);
      case 1: return tree(depth - 1) * tree(depth - 1);
      default: return pow(tree(depth - 1), 1 + pick(3));
    }
  };
  for (int round = 0; round < 60; ++round) {
    ex const e = tree(4);
    CAPTURE(e);
    polynomial_expansion const x_e = expand_polynomial(e, 1000000);
    REQUIRE(x_e.outcome == status::expanded);
    CHECK((x_e.value - e.expand()).expand().is_zero());
  }
  SECTION("functions and roots are unknowns: 0 where it is 0 whatever they are, and only there") {
    ex const s = GiNaC::sin(x), r = GiNaC::sqrt(y);
    CHECK(expand_polynomial((s + r) * (s - r) - (s * s - r * r), 100).value.is_zero());
    // sqrt(x*y) = sqrt(x)*sqrt(y) is a relation between them, not a polynomial 0.
    CHECK_FALSE(expand_polynomial(GiNaC::sqrt(x * y) - GiNaC::sqrt(x) * r, 100).value.is_zero());
    CHECK(expand_polynomial(GiNaC::I * x, 100).outcome == status::not_polynomial);
  }
  SECTION("a sum of a node with itself, 60 deep: linear in the nodes, not 2^60 paths") {
    ex e = x - y;
    for (int k = 0; k < 60; ++k) e = GiNaC::dynallocate<GiNaC::add>(GiNaC::exvector{e, e});
    polynomial_expansion const x_e = expand_polynomial(e, 10);
    REQUIRE(x_e.outcome == status::expanded);
    CHECK((x_e.value - GiNaC::pow(2, 60) * (x - y)).expand().is_zero());
  }
  SECTION("stopped as soon as a step passes the budget, a power's included") {
    ex const chain = pow(x + y + z + 1, 40);  // 12341 terms
    CHECK(expand_polynomial(chain, 12341).outcome == status::expanded);
    CHECK(expand_polynomial(chain, 12340).outcome == status::too_large);
    CHECK(expand_polynomial(pow(x + y + z + 1, 100000), 1000).outcome == status::too_large);
    // Past the budget in a step, even if the whole comes back small.
    ex const written_out = pow(x, 4) + 4 * pow(x, 3) * y + 6 * x * x * y * y + 4 * x * pow(y, 3) + pow(y, 4);
    CHECK(expand_polynomial(pow(x + y, 4) - written_out, 5).value.is_zero());
    CHECK(expand_polynomial(pow(x + y, 4) - written_out, 4).outcome == status::too_large);
  }
}
