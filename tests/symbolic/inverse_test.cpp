// SPDX-License-Identifier: GPL-2.0-or-later
// tests/symbolic/inverse_test.cpp: what qinv and cinv satisfy, proved symbolically; where an identity holds only
// on part of the space, the residual and its condition.
#include "symbolic/inverse.hpp"

#include "symbolic/cb.hpp"
#include "symbolic/hamilton.hpp"
#include "symbolic/norm.hpp"
#include "symbolic/residual.hpp"
#include "tests/support/symbolic_matchers.hpp"

#include <catch2/catch.hpp>

namespace sym = mathc::sym;
using mathc::quat_mode;
using mathc::test::is_identically;

TEST_CASE("inv_left and inv_right: qinv(U)^U == x0 == U^qinv(U)", "[symbolic][inverse][identity]") {
  auto const u = sym::quat_symbols("U");
  CHECK_THAT(sym::hamilton(sym::qinv(u), u), is_identically(sym::x0()));
  CHECK_THAT(sym::hamilton(u, sym::qinv(u)), is_identically(sym::x0()));
}

TEST_CASE("cinv_prose: U*(U/sumsq(U)) == x0 on each side", "[symbolic][inverse][cb][identity]") {
  auto const u = sym::quat_symbols("U");
  sym::quat const prose = sym::scale(1 / sym::sumsq(u), u);
  CHECK_THAT(sym::cb(u, prose), is_identically(sym::x0()));
  CHECK_THAT(sym::cb(prose, u), is_identically(sym::x0()));
}

TEST_CASE("cinv_formula: U*cinv(U) == x0 fails, and holds where U3 == 0", "[symbolic][inverse][cb][identity]") {
  auto const u = sym::quat_symbols("U");
  sym::quat const r = sym::residual(sym::cb(u, sym::cinv(u)), sym::x0());
  CHECK_FALSE(sym::is_zero(r));
  // U*cinv(U) - x0 = -2 U3 [U3 -U2 U1 U0] / sumsq(U).
  CHECK_THAT(r, is_identically(sym::scale(-2 * u[3] / sym::sumsq(u), sym::quat{u[3], -u[2], u[1], u[0]})));
  GiNaC::exmap const u3_is_0{{u[3], 0}};
  CHECK(sym::is_zero(sym::subs(r, u3_is_0)));
  CHECK(sym::is_zero(sym::subs(sym::residual(sym::cb(sym::cinv(u), u), sym::x0()), u3_is_0)));
}

TEST_CASE("dual_inv_left and dual_inv_right: qinv(A)^A == x0 == A^qinv(A) in dual mode",
          "[symbolic][inverse][identity]") {
  auto const a = sym::cquat_symbols("A");
  sym::cquat const inv = sym::qinv(a, quat_mode::dual);
  CHECK_THAT(sym::hamilton(inv, a, quat_mode::dual), is_identically(sym::make_cquat(sym::x0())));
  CHECK_THAT(sym::hamilton(a, inv, quat_mode::dual), is_identically(sym::make_cquat(sym::x0())));
}

TEST_CASE("default_inv: qinv(A)^A == x0 holds where sumsq(Ar) == sumsq(Ai)", "[symbolic][inverse][identity]") {
  auto const a = sym::cquat_symbols("A");
  sym::cquat const inv = sym::qinv(a, quat_mode::standard);
  // (Ai° - i*Ar°)^(Ar + i*Ai) = det(A) + i*(sumsq(Ai) - sumsq(Ar)), and det(A) = [2 dot(Ar,Ai) 0 0 0].
  GiNaC::ex const gap = (sym::sumsq(a.im) - sym::sumsq(a.re)) / (2 * sym::dot(a.re, a.im));
  sym::cquat const expected{sym::x0(), sym::quat{gap, 0, 0, 0}};
  CHECK_THAT(sym::hamilton(inv, a, quat_mode::standard), is_identically(expected));
  CHECK_THAT(sym::hamilton(a, inv, quat_mode::standard), is_identically(expected));
  SECTION("the IK input cR = x0*r + 1i*(x0*r) has equal norms, so qinv(cR) is its inverse") {
    auto const r = sym::quat_symbols("r");
    sym::quat const x0r = sym::cb(sym::x0(), r);
    sym::cquat const cr{x0r, x0r};
    CHECK_THAT(sym::hamilton(sym::qinv(cr, quat_mode::standard), cr, quat_mode::standard),
               is_identically(sym::make_cquat(sym::x0())));
  }
}
