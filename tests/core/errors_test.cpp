// SPDX-License-Identifier: GPL-2.0-or-later
// tests/core/errors_test.cpp: out-of-domain and ill-shaped arguments are errors naming the operation and the
// value, never a NaN.
#include "core/lang/error.hpp"
#include "core/inverse.hpp"
#include "core/lang/mode.hpp"
#include "core/norm.hpp"
#include "core/quat.hpp"

#include "tests/support/error_matchers.hpp"

#include <catch2/catch.hpp>

using namespace mathc::num;
using mathc::error_kind;
using mathc::quat_mode;
using mathc::test::is_error;

TEST_CASE("inverses of null elements are not invertible", "[core][inverse][error]") {
  quat const zero = quat::Zero();
  CHECK_THROWS_MATCHES(qinv(zero), mathc::error,
                       is_error(error_kind::domain, "qinv: [0 0 0 0] is not invertible (sumsq is 0)"));
  CHECK_THROWS_MATCHES(cinv(zero), mathc::error,
                       is_error(error_kind::domain, "cinv: [0 0 0 0] is not invertible (sumsq is 0)"));

  SECTION("a real complex quaternion has det 0 in default mode") {
    cquat const real_one(1, 0, 0, 0);
    CHECK_THROWS_MATCHES(
        qinv(real_one, quat_mode::standard), mathc::error,
        is_error(error_kind::domain, "qinv: [1 0 0 0] is not invertible in default mode (det is [0 0 0 0])"));
  }
  SECTION("a purely imaginary complex quaternion has no dual-mode inverse") {
    cquat const imaginary(complex(0, 1), 0, 0, 0);
    CHECK_THROWS_MATCHES(
        qinv(imaginary, quat_mode::dual), mathc::error,
        is_error(error_kind::domain, "qinv: [1i 0 0 0] is not invertible in dual mode (its real part is 0)"));
  }
}

TEST_CASE("unitV of zero has no direction", "[core][norm][error]") {
  CHECK_THROWS_MATCHES(unit_v(quat(quat::Zero())), mathc::error,
                       is_error(error_kind::domain, "unitV: [0 0 0 0] has magnitude 0, so it has no direction"));
  CHECK_THROWS_MATCHES(unit_v(0.0), mathc::error,
                       is_error(error_kind::domain, "unitV: 0 has magnitude 0, so it has no direction"));
}

TEST_CASE("heronf of sides that form no triangle", "[core][norm][error]") {
  CHECK_THROWS_MATCHES(heronf(1, 2, 10), mathc::error,
                       is_error(error_kind::domain, "heronf: sides 1, 2, 10 form no triangle"));
}

TEST_CASE("a non-4-vector where a quaternion is required", "[core][quat][error]") {
  Eigen::MatrixXd const row3 = Eigen::MatrixXd::Ones(1, 3);
  CHECK_THROWS_MATCHES(to_quat(row3, "qinv"), mathc::error,
                       is_error(error_kind::other, "qinv: expected a quaternion (1x4 or 4x1), got 1x3"));
  Eigen::MatrixXd column(4, 1);
  column << 1, 2, 3, 4;
  CHECK(to_quat(column, "qinv") == quat(1, 2, 3, 4));
  CHECK(to_quat(column.transpose(), "qinv") == quat(1, 2, 3, 4));
}

TEST_CASE("QuaternionMode takes 0 or 1", "[core][mode][error]") {
  CHECK(mathc::quaternion_mode(0) == quat_mode::standard);
  CHECK(mathc::quaternion_mode(1) == quat_mode::dual);
  CHECK_THROWS_MATCHES(mathc::quaternion_mode(2), mathc::error,
                       Catch::Message("QuaternionMode: expected 0 (default) or 1 (dual), got 2"));
}
