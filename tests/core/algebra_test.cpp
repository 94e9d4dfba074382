// SPDX-License-Identifier: GPL-2.0-or-later
// tests/core/algebra_test.cpp: the numeric products held to an outside reference (Eigen::Quaterniond) and to the
// first identities the page states, at seeded random points.
#include "core/cb.hpp"
#include "core/det.hpp"
#include "core/hamilton.hpp"
#include "core/inverse.hpp"
#include "core/norm.hpp"
#include "tests/support/matchers.hpp"
#include "tests/support/random.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

using namespace mathc::num;
using mathc::quat_mode;
using mathc::test::approx_equal;
using mathc::test::random_source;

namespace {

int const trials = 1000;

/// Math-c's scalar-first [a b c d] as Eigen's Quaterniond, whose constructor is (w, x, y, z) but whose storage,
/// coeffs(), is (x, y, z, w).
Eigen::Quaterniond to_eigen(const quat& q) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]); }
quat from_eigen(const Eigen::Quaterniond& q) { return quat(q.w(), q.x(), q.y(), q.z()); }

}  // namespace

TEST_CASE("hamilton agrees with Eigen::Quaterniond multiplication", "[core][hamilton]") {
  random_source rng(1);
  CAPTURE(rng.seed());
  for (int t = 0; t < trials; ++t) {
    quat const u = rng.quat(), v = rng.quat();
    CAPTURE(u, v);
    REQUIRE_THAT(hamilton(u, v), approx_equal(from_eigen(to_eigen(u) * to_eigen(v))));
  }
}

TEST_CASE("conventions: scalar first, i^j == k, j^k == i, k^i == j, i^i == -x0", "[core][hamilton]") {
  quat const i(0, 1, 0, 0), j(0, 0, 1, 0), k(0, 0, 0, 1);
  CHECK(hamilton(i, j) == k);
  CHECK(hamilton(j, k) == i);
  CHECK(hamilton(k, i) == j);
  CHECK(hamilton(i, i) == -x0());
  CHECK(hamilton(x0(), i) == i);
  CHECK(conj(quat(1, 2, 3, 4)) == quat(1, -2, -3, -4));
}

TEST_CASE("x0*V == [v0 -v1 -v2 v3] and U*x0 == [u0 u1 u2 -u3]", "[core][cb]") {
  quat const u(1, 2, 3, 4);
  CHECK(cb(x0(), u) == quat(1, -2, -3, 4));
  CHECK(cb(u, x0()) == quat(1, 2, 3, -4));
}

TEST_CASE("transform: U*V == (x0*V)^(U*x0)", "[core][cb][identity]") {
  random_source rng(2);
  CAPTURE(rng.seed());
  for (int t = 0; t < trials; ++t) {
    quat const u = rng.quat(), v = rng.quat();
    CAPTURE(u, v);
    REQUIRE_THAT(cb(u, v), approx_equal(hamilton(cb(x0(), v), cb(u, x0()))));
  }
}

TEST_CASE("associative: U*(V*S) == (U*V)*S fails", "[core][cb][identity]") {
  quat const u(1, 0, 0, 0), v(0, 1, 0, 0), s(0, 1, 0, 0);  // U*(V*S) = [1 0 0 0], (U*V)*S = [-1 0 0 0]
  CHECK(cb(u, cb(v, s)) == quat(1, 0, 0, 0));
  CHECK(cb(cb(u, v), s) == quat(-1, 0, 0, 0));
}

TEST_CASE("inv_left and inv_right: qinv(U)^U == x0 == U^qinv(U)", "[core][inverse][identity]") {
  random_source rng(3);
  CAPTURE(rng.seed());
  for (int t = 0; t < trials; ++t) {
    quat const u = rng.quat();
    CAPTURE(u);
    REQUIRE_THAT(hamilton(qinv(u), u), approx_equal(x0()));
    REQUIRE_THAT(hamilton(u, qinv(u)), approx_equal(x0()));
  }
}

TEST_CASE("the mode rule: standard mode is complex arithmetic, dual mode drops Ai^Bi", "[core][cquat]") {
  random_source rng(4);
  CAPTURE(rng.seed());
  for (int t = 0; t < 100; ++t) {
    cquat const a = rng.cquat(), b = rng.cquat();
    CAPTURE(a, b);
    // Standard mode is the Hamilton formula over complex scalars.
    cquat expected;
    expected << a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
        a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
        a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
        a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
    REQUIRE_THAT(hamilton(a, b, quat_mode::standard), approx_equal(expected));
    cquat const ai_bi = hamilton(a.imag(), b.imag()).cast<complex>();
    REQUIRE_THAT(hamilton(a, b, quat_mode::dual), approx_equal(cquat(expected + ai_bi)));
  }
}

TEST_CASE("dual-mode qinv is a two-sided inverse", "[core][inverse][cquat][identity]") {
  random_source rng(5);
  CAPTURE(rng.seed());
  cquat const one = x0().cast<complex>();
  for (int t = 0; t < trials; ++t) {
    cquat const a = rng.cquat();
    CAPTURE(a);
    REQUIRE_THAT(hamilton(qinv(a, quat_mode::dual), a, quat_mode::dual), approx_equal(one));
    REQUIRE_THAT(hamilton(a, qinv(a, quat_mode::dual), quat_mode::dual), approx_equal(one));
  }
}

TEST_CASE("default-mode qinv is a left inverse where sumsq(Ar) == sumsq(Ai)", "[core][inverse][cquat][identity]") {
  random_source rng(6);
  CAPTURE(rng.seed());
  cquat const one = x0().cast<complex>();
  for (int t = 0; t < trials; ++t) {
    quat const ar = rng.quat();
    quat const ai = rng.quat().normalized() * ar.norm();
    cquat const a = make_cquat(ar, ai);
    CAPTURE(a);
    REQUIRE_THAT(hamilton(qinv(a, quat_mode::standard), a, quat_mode::standard), approx_equal(one, 1e-10));
  }
  // And not in general: A = [1 0 0 0] + i*[1 1 0 0] has det(A) = [2 0 0 0] but unequal norms.
  cquat const a = make_cquat(quat(1, 0, 0, 0), quat(1, 1, 0, 0));
  CHECK_FALSE(mathc::num::is_approx(hamilton(qinv(a, quat_mode::standard), a, quat_mode::standard), one, 1e-6));
}

TEST_CASE("det(A) == [2*dot(Ar,Ai) 0 0 0]", "[core][det][identity]") {
  random_source rng(7);
  CAPTURE(rng.seed());
  for (int t = 0; t < trials; ++t) {
    cquat const a = rng.cquat();
    CAPTURE(a);
    REQUIRE_THAT(det(a), approx_equal(quat(2 * dot(quat(a.real()), quat(a.imag())), 0, 0, 0)));
  }
}

TEST_CASE("cinv follows the formula: U*cinv(U) == x0 only where U3 == 0", "[core][inverse][identity]") {
  quat const planar(1, 2, 3, 0), spatial(1, 2, 3, 4);
  CHECK_THAT(cb(planar, cinv(planar)), approx_equal(x0()));
  CHECK_FALSE(mathc::num::is_approx(cb(spatial, cinv(spatial)), x0(), 1e-6));
  // The prose's U/sumsq(U) is a right inverse everywhere: U*U = [sumsq(U) 0 0 0].
  CHECK_THAT(cb(spatial, quat(spatial / sumsq(spatial))), approx_equal(x0()));
}

TEST_CASE("sumsq, dot, unitV and heronf", "[core][norm]") {
  CHECK(sumsq(quat(1, 2, 3, 4)) == 30);
  CHECK(sumsq(cquat(complex(1, 1), 2, 0, complex(0, 3))) == 15);
  CHECK(dot(quat(1, 2, 3, 4), quat(4, 3, 2, 1)) == 20);
  CHECK(dot(cquat(complex(0, 1), 0, 0, 0), cquat(complex(0, 1), 0, 0, 0)) == complex(1, 0));  // conj on the left
  CHECK_THAT(unit_v(quat(0, 3, 0, 4)), approx_equal(quat(0, 0.6, 0, 0.8)));
  CHECK(unit_v(-2.5) == -1);
  CHECK(heronf(3, 4, 5) == Approx(6));
  CHECK(heronf(1, 1, 2) == 0);  // degenerate: the radicand rounds to about 0
}
