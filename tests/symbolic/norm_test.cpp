// SPDX-License-Identifier: GPL-2.0-or-later
// tests/symbolic/norm_test.cpp: the norms' definitions and the unit vector's magnitude, symbolically.
#include "symbolic/norm.hpp"

#include "symbolic/residual.hpp"
#include "tests/support/symbolic_matchers.hpp"

#include <catch2/catch.hpp>

namespace sym = mathc::sym;
using mathc::test::is_identically;

TEST_CASE("unit_magnitude: sumsq(unitV(U)) == 1", "[symbolic][norm][identity]") {
  CHECK_THAT(sym::sumsq(sym::unit_v(sym::quat_symbols("U"))), is_identically(GiNaC::ex(1)));
  CHECK_THAT(sym::sumsq(sym::unit_v(sym::cquat_symbols("A"))), is_identically(GiNaC::ex(1)));
}

TEST_CASE("dot conjugates its first argument, as Octave's does", "[symbolic][norm]") {
  auto const a = sym::cquat_symbols("A");
  sym::complex const aa = sym::dot(a, a);
  CHECK_THAT(aa.re, is_identically(sym::sumsq(a)));
  CHECK_THAT(aa.im, is_identically(GiNaC::ex(0)));
  // dot(i*x0, x0) = conj(i) = -i.
  sym::complex const d = sym::dot(sym::make_cquat(sym::zero(), sym::x0()), sym::make_cquat(sym::x0()));
  CHECK_THAT(d, is_identically(sym::complex{0, -1}));
}

TEST_CASE("heronf: the 3-4-5 triangle has area 6", "[symbolic][norm]") {
  CHECK_THAT(sym::heronf(3, 4, 5), is_identically(GiNaC::ex(6)));
  CHECK_THAT(sym::heronf(1, 1, 2), is_identically(GiNaC::ex(0)));  // degenerate: area 0, not an error
}
