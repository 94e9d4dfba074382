// SPDX-License-Identifier: GPL-2.0-or-later
// tests/symbolic/errors_test.cpp: out-of-domain arguments are errors naming the operation and the value, as the
// numeric twin's (tests/core/errors_test.cpp), never an expression that evaluates to a NaN.
#include "core/lang/error.hpp"
#include "symbolic/inverse.hpp"
#include "symbolic/norm.hpp"
#include "symbolic/quat.hpp"

#include "tests/support/error_matchers.hpp"

#include <catch2/catch.hpp>

namespace sym = mathc::sym;
using mathc::error_kind;
using mathc::quat_mode;
using mathc::test::is_error;

TEST_CASE("inverses of null elements are not invertible", "[symbolic][inverse][error]") {
  sym::quat const zero = sym::zero();
  CHECK_THROWS_MATCHES(sym::qinv(zero), mathc::error,
                       is_error(error_kind::domain, "qinv: [0 0 0 0] is not invertible (sumsq is 0)"));
  CHECK_THROWS_MATCHES(sym::cinv(zero), mathc::error,
                       is_error(error_kind::domain, "cinv: [0 0 0 0] is not invertible (sumsq is 0)"));

  SECTION("a quaternion that is zero only after normal() is still zero") {
    GiNaC::ex const u0 = sym::symbol("U0");
    sym::quat const hidden{GiNaC::pow(u0 + 1, 2) - u0 * u0 - 2 * u0 - 1, 0, 0, 0};
    CHECK_THROWS_MATCHES(sym::qinv(hidden), mathc::error, is_error(error_kind::domain));
  }
  SECTION("a real complex quaternion has det 0 in default mode") {
    CHECK_THROWS_MATCHES(
        sym::qinv(sym::make_cquat(sym::x0()), quat_mode::standard), mathc::error,
        is_error(error_kind::domain, "qinv: [1 0 0 0] is not invertible in default mode (det is [0 0 0 0])"));
  }
  SECTION("a purely imaginary complex quaternion has no dual-mode inverse") {
    sym::cquat const imaginary{sym::zero(), sym::x0()};
    CHECK_THROWS_MATCHES(
        sym::qinv(imaginary, quat_mode::dual), mathc::error,
        is_error(error_kind::domain, "qinv: [I 0 0 0] is not invertible in dual mode (its real part is 0)"));
  }
  SECTION("a symbolic quaternion is invertible") {
    CHECK_NOTHROW(sym::qinv(sym::quat_symbols("U")));
    CHECK_NOTHROW(sym::qinv(sym::cquat_symbols("A"), quat_mode::standard));
  }
}

TEST_CASE("unitV of zero has no direction", "[symbolic][norm][error]") {
  CHECK_THROWS_MATCHES(sym::unit_v(sym::zero()), mathc::error,
                       is_error(error_kind::domain, "unitV: [0 0 0 0] has magnitude 0, so it has no direction"));
  CHECK_THROWS_WITH(sym::unit_v(sym::make_cquat(sym::zero())),
                    "unitV: [0 0 0 0] has magnitude 0, so it has no direction");
  CHECK_THROWS_WITH(sym::unit_v(GiNaC::ex(0)), "unitV: 0 has magnitude 0, so it has no direction");
  CHECK_THROWS_WITH(sym::unit_v(sym::complex{0, 0}), "unitV: 0 has magnitude 0, so it has no direction");
}

TEST_CASE("heronf of sides that form no triangle", "[symbolic][norm][error]") {
  CHECK_THROWS_MATCHES(sym::heronf(1, 2, 10), mathc::error,
                       is_error(error_kind::domain, "heronf: sides 1, 2, 10 form no triangle"));
}
