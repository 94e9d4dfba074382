// SPDX-License-Identifier: GPL-2.0-or-later
// tests/symbolic/cb_test.cpp: the CB product's identities, proved symbolically, and its non-associativity on an
// exact counterexample.
#include "symbolic/cb.hpp"

#include "symbolic/hamilton.hpp"
#include "symbolic/residual.hpp"
#include "tests/support/symbolic_matchers.hpp"

#include <catch2/catch.hpp>

namespace sym = mathc::sym;
using mathc::quat_mode;
using mathc::test::is_identically;

TEST_CASE("transform: U*V == (x0*V)^(U*x0)", "[symbolic][cb][identity]") {
  auto const u = sym::quat_symbols("U"), v = sym::quat_symbols("V");
  CHECK_THAT(sym::cb(u, v), is_identically(sym::hamilton(sym::cb(sym::x0(), v), sym::cb(u, sym::x0()))));
}

TEST_CASE("x0*V == [v0 -v1 -v2 v3] and U*x0 == [u0 u1 u2 -u3]", "[symbolic][cb]") {
  auto const u = sym::quat_symbols("U");
  CHECK_THAT(sym::cb(sym::x0(), u), is_identically(sym::quat{u[0], -u[1], -u[2], u[3]}));
  CHECK_THAT(sym::cb(u, sym::x0()), is_identically(sym::quat{u[0], u[1], u[2], -u[3]}));
}

TEST_CASE("the plane: CB is the complex product (u0 + u1 i) conj(v0 + v1 i)", "[symbolic][cb]") {
  GiNaC::ex const u0 = sym::symbol("U0"), u1 = sym::symbol("U1"), v0 = sym::symbol("V0"), v1 = sym::symbol("V1");
  CHECK_THAT(sym::cb(sym::quat{u0, u1, 0, 0}, sym::quat{v0, v1, 0, 0}),
             is_identically(sym::quat{u0 * v0 + u1 * v1, u1 * v0 - u0 * v1, 0, 0}));
}

TEST_CASE("associative: U*(V*S) == (U*V)*S fails", "[symbolic][cb][identity]") {
  SECTION("on the exact counterexample U = [1 0 0 0], V = S = [0 1 0 0]") {
    sym::quat const u{1, 0, 0, 0}, v{0, 1, 0, 0}, s{0, 1, 0, 0};
    CHECK_THAT(sym::cb(u, sym::cb(v, s)), is_identically(sym::quat{1, 0, 0, 0}));
    CHECK_THAT(sym::cb(sym::cb(u, v), s), is_identically(sym::quat{-1, 0, 0, 0}));
  }
  SECTION("the symbolic residual is not zero") {
    auto const u = sym::quat_symbols("U"), v = sym::quat_symbols("V"), s = sym::quat_symbols("S");
    CHECK_FALSE(sym::is_zero(sym::residual(sym::cb(u, sym::cb(v, s)), sym::cb(sym::cb(u, v), s))));
  }
  SECTION("V*(S*S) is sumsq(S)*(V*x0), so the bracketing of V*S*S matters") {
    // S*S = [sumsq(S) 0 0 0]; docs/algebra.md's "V*(θ*θ) is just sumsq(θ)*V" holds only where V(3) == 0, as in the
    // page's example V = [1.2 3.4 4.2 0].
    auto const v = sym::quat_symbols("V"), s = sym::quat_symbols("S");
    GiNaC::ex const sumsq_s = s[0] * s[0] + s[1] * s[1] + s[2] * s[2] + s[3] * s[3];
    CHECK_THAT(sym::cb(s, s), is_identically(sym::quat{sumsq_s, 0, 0, 0}));
    CHECK_THAT(sym::cb(v, sym::cb(s, s)), is_identically(sym::scale(sumsq_s, sym::cb(v, sym::x0()))));
    CHECK_FALSE(sym::is_zero(sym::residual(sym::cb(v, sym::cb(s, s)), sym::scale(sumsq_s, v))));
    sym::quat const vn{v[0], v[1], v[2], 0};
    CHECK_THAT(sym::cb(vn, sym::cb(s, s)), is_identically(sym::scale(sumsq_s, vn)));
  }
}

TEST_CASE("Bn*x0 == Bn when Bn(3) == 0", "[symbolic][cb][identity]") {
  auto const b = sym::quat_symbols("B");
  sym::quat const bn{b[0], b[1], b[2], 0};
  CHECK_THAT(sym::cb(bn, sym::x0()), is_identically(bn));
  CHECK_FALSE(sym::is_zero(sym::residual(sym::cb(sym::x0(), b), b)));
}

TEST_CASE("complex CB follows the mode rule", "[symbolic][cb]") {
  auto const a = sym::cquat_symbols("A"), b = sym::cquat_symbols("B");
  CHECK_THAT(sym::cb(a, b, quat_mode::standard),
             is_identically(sym::cquat{sym::subtract(sym::cb(a.re, b.re), sym::cb(a.im, b.im)),
                                       sym::add(sym::cb(a.im, b.re), sym::cb(a.re, b.im))}));
  CHECK_THAT(sym::cb(a, b, quat_mode::dual),
             is_identically(sym::cquat{sym::cb(a.re, b.re), sym::add(sym::cb(a.im, b.re), sym::cb(a.re, b.im))}));
}
