// SPDX-License-Identifier: GPL-2.0-or-later
// tests/symbolic/det_test.cpp: what det(A) = Ai°^Ar + Ar°^Ai reduces to.
#include "symbolic/det.hpp"

#include "symbolic/norm.hpp"
#include "tests/support/symbolic_matchers.hpp"

#include <catch2/catch.hpp>

namespace sym = mathc::sym;
using mathc::test::is_identically;

TEST_CASE("det_reduces: det(A) == [2*dot(Ar,Ai) 0 0 0]", "[symbolic][det][identity]") {
  auto const a = sym::cquat_symbols("A");
  CHECK_THAT(sym::det(a), is_identically(sym::quat{2 * sym::dot(a.re, a.im), 0, 0, 0}));
  SECTION("a real or a purely imaginary complex quaternion has det 0") {
    CHECK_THAT(sym::det(sym::make_cquat(a.re)), is_identically(sym::zero()));
    CHECK_THAT(sym::det(sym::cquat{sym::zero(), a.im}), is_identically(sym::zero()));
  }
}
