// SPDX-License-Identifier: GPL-2.0-or-later
// tests/symbolic/hamilton_test.cpp: the conventions of the Hamilton product and the conjugates, exactly.
#include "symbolic/hamilton.hpp"

#include "tests/support/symbolic_matchers.hpp"

#include <catch2/catch.hpp>

namespace sym = mathc::sym;
using mathc::quat_mode;
using mathc::test::is_identically;

TEST_CASE("conventions: scalar first, i^j == k, j^k == i, k^i == j, i^i == -x0", "[symbolic][hamilton]") {
  sym::quat const i{0, 1, 0, 0}, j{0, 0, 1, 0}, k{0, 0, 0, 1};
  CHECK_THAT(sym::hamilton(i, j), is_identically(k));
  CHECK_THAT(sym::hamilton(j, k), is_identically(i));
  CHECK_THAT(sym::hamilton(k, i), is_identically(j));
  CHECK_THAT(sym::hamilton(i, i), is_identically(sym::scale(-1, sym::x0())));
  CHECK_THAT(sym::hamilton(j, i), is_identically(sym::scale(-1, k)));
  CHECK_THAT(sym::hamilton(sym::x0(), i), is_identically(i));
}

TEST_CASE("associative: U^(V^S) == (U^V)^S", "[symbolic][hamilton][identity]") {
  auto const u = sym::quat_symbols("U"), v = sym::quat_symbols("V"), s = sym::quat_symbols("S");
  CHECK_THAT(sym::hamilton(u, sym::hamilton(v, s)), is_identically(sym::hamilton(sym::hamilton(u, v), s)));
}

TEST_CASE("conj_product: (U^V)° == V°^U°", "[symbolic][hamilton][identity]") {
  auto const u = sym::quat_symbols("U"), v = sym::quat_symbols("V");
  CHECK_THAT(sym::conj(sym::hamilton(u, v)), is_identically(sym::hamilton(sym::conj(v), sym::conj(u))));
  CHECK_THAT(sym::hamilton(u, sym::conj(u)),
             is_identically(sym::quat{u[0] * u[0] + u[1] * u[1] + u[2] * u[2] + u[3] * u[3], 0, 0, 0}));
}

TEST_CASE("the conjugates of a complex quaternion: A° conjugates the units, cj(A) conjugates i",
          "[symbolic][hamilton]") {
  auto const a = sym::cquat_symbols("A");
  CHECK_THAT(sym::conj(a), is_identically(sym::cquat{sym::conj(a.re), sym::conj(a.im)}));
  CHECK_THAT(sym::cconj(a), is_identically(sym::cquat{a.re, sym::scale(-1, a.im)}));
}

TEST_CASE("the modes: i*i is -1 in default mode and 0 in dual mode", "[symbolic][hamilton]") {
  sym::cquat const i_x0 = sym::make_cquat(sym::zero(), sym::x0());  // the complex quaternion 1i*x0
  CHECK_THAT(sym::hamilton(i_x0, i_x0, quat_mode::standard),
             is_identically(sym::make_cquat(sym::scale(-1, sym::x0()))));
  CHECK_THAT(sym::hamilton(i_x0, i_x0, quat_mode::dual), is_identically(sym::make_cquat(sym::zero())));
  SECTION("both modes are associative") {
    auto const a = sym::cquat_symbols("A"), b = sym::cquat_symbols("B"), c = sym::cquat_symbols("C");
    for (quat_mode const mode : {quat_mode::standard, quat_mode::dual}) {
      CAPTURE(mathc::to_string(mode));
      CHECK_THAT(sym::hamilton(a, sym::hamilton(b, c, mode), mode),
                 is_identically(sym::hamilton(sym::hamilton(a, b, mode), c, mode)));
    }
  }
}
