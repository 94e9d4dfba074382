// SPDX-License-Identifier: GPL-2.0-or-later
// tests/symbolic/quat_test.cpp: the symbol registry, the names of the symbols, and the exact conversions between
// doubles and GiNaC numbers.
#include "symbolic/quat.hpp"

#include "core/lang/error.hpp"
#include "symbolic/format.hpp"
#include "tests/support/symbolic_matchers.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

namespace sym = mathc::sym;
namespace num = mathc::num;

TEST_CASE("symbol returns the same symbol object for the same name", "[symbolic][quat]") {
  GiNaC::ex const first = sym::symbol("k1"), second = sym::symbol("k1");
  CHECK(first.is_equal(second));
  CHECK((first - second).is_zero());
  SECTION("a symbol made elsewhere with the same name is another symbol") {
    CHECK_FALSE((first - GiNaC::realsymbol("k1")).is_zero());
  }
  SECTION("quat_symbols and cquat_symbols draw from the same registry") {
    CHECK(sym::quat_symbols("U")[2].is_equal(sym::symbol("U2")));
    CHECK(sym::cquat_symbols("A").im[3].is_equal(sym::symbol("Ai3")));
  }
}

TEST_CASE("symbols are named as the interface says: U0..U3, Ar0..Ai3, zr zi", "[symbolic][quat]") {
  CHECK(sym::format_quat(sym::quat_symbols("U")) == "[U0 U1 U2 U3]");
  sym::cquat const a = sym::cquat_symbols("A");
  CHECK(sym::format_quat(a.re) == "[Ar0 Ar1 Ar2 Ar3]");
  CHECK(sym::format_quat(a.im) == "[Ai0 Ai1 Ai2 Ai3]");
  sym::complex const z = sym::complex_symbol("z");
  CHECK(sym::format_number(z.re) == "zr");
  CHECK(sym::format_number(z.im) == "zi");
  SECTION("the symbols are real: conjugation leaves them alone") {
    CHECK(sym::quat_symbols("U")[0].conjugate().is_equal(sym::symbol("U0")));
  }
}

TEST_CASE("from_numeric is the exact rational value of the double", "[symbolic][quat]") {
  CHECK(sym::from_numeric(0.5).is_equal(GiNaC::numeric(1, 2)));
  CHECK(sym::from_numeric(-3.0).is_equal(GiNaC::numeric(-3)));
  // 0.1 is not 1/10 as a double but 3602879701896397/2^55.
  CHECK(sym::from_numeric(0.1).is_equal(GiNaC::numeric(3602879701896397) / GiNaC::pow(2, 55)));
  CHECK(GiNaC::ex_to<GiNaC::numeric>(sym::from_numeric(0.1)).is_rational());
  CHECK_THAT(sym::from_numeric(num::quat(1, 0.5, -2, 0.25)),
             mathc::test::is_identically(sym::quat{1, GiNaC::numeric(1, 2), -2, GiNaC::numeric(1, 4)}));
  CHECK_THROWS_AS(sym::from_numeric(std::numeric_limits<double>::quiet_NaN()), mathc::error);
}

TEST_CASE("from_numeric takes subnormal doubles exactly, which CLN's double-floats do not have", "[symbolic][quat]") {
  double const smallest = std::numeric_limits<double>::denorm_min();  // 2^-1074
  CHECK(sym::from_numeric(smallest).is_equal(GiNaC::pow(2, -1074)));
  CHECK(sym::from_numeric(-3 * smallest).is_equal(-3 * GiNaC::pow(2, -1074)));
  // The largest subnormal, (2^52 - 1) * 2^-1074, and the smallest normal, 2^-1022, on either side of the switch.
  double const largest = std::numeric_limits<double>::min() - smallest;
  CHECK(sym::from_numeric(largest).is_equal((GiNaC::pow(2, 52) - 1) * GiNaC::pow(2, -1074)));
  CHECK(sym::from_numeric(std::numeric_limits<double>::min()).is_equal(GiNaC::pow(2, -1022)));
  CHECK(sym::to_numeric(sym::from_numeric(largest)) == largest);
}

TEST_CASE("to_numeric evaluates to double and refuses what is not a real number", "[symbolic][quat]") {
  CHECK(sym::to_numeric(GiNaC::ex(GiNaC::numeric(1, 4))) == 0.25);
  CHECK(sym::to_numeric(GiNaC::sqrt(GiNaC::ex(2))) == Approx(std::sqrt(2.0)).epsilon(1e-15));
  CHECK(sym::to_numeric(sym::from_numeric(num::quat(1, 2, 3, 4))) == num::quat(1, 2, 3, 4));
  CHECK_THROWS_WITH(sym::to_numeric(GiNaC::ex(sym::symbol("k1"))), "to_numeric: k1 does not evaluate to a real number");
  CHECK_THROWS_WITH(sym::to_numeric(GiNaC::sqrt(GiNaC::ex(-1))), "to_numeric: I does not evaluate to a real number");
  CHECK_THROWS_AS(sym::to_numeric(sym::quat_symbols("U")), mathc::error);
  CHECK_THROWS_AS(sym::to_numeric(GiNaC::pow(GiNaC::ex(10), 400)), mathc::error);
}

TEST_CASE("bind and subs substitute a variable's value for its symbols", "[symbolic][quat]") {
  GiNaC::exmap m;
  sym::bind(m, "U", num::quat(1, 2, 3, 4));
  sym::bind(m, "A", num::cquat(num::complex(1, -1), 2, 0, num::complex(0, 0.5)));
  sym::bind(m, "z", num::complex(3, 4));
  sym::bind(m, "k", 0.5);
  CHECK(sym::to_numeric(sym::subs(sym::quat_symbols("U"), m)) == num::quat(1, 2, 3, 4));
  CHECK(sym::to_numeric(sym::subs(sym::cquat_symbols("A"), m)) ==
        num::cquat(num::complex(1, -1), 2, 0, num::complex(0, 0.5)));
  CHECK(sym::to_numeric(sym::subs(sym::complex_symbol("z"), m)) == num::complex(3, 4));
  CHECK(sym::to_numeric(sym::subs(GiNaC::ex(sym::symbol("k")), m)) == 0.5);
}
