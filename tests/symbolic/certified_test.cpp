// SPDX-License-Identifier: GPL-2.0-or-later
// tests/symbolic/certified_test.cpp: symbolic/certified.hpp, with values checked by hand and at 400 digits. The
// traps are constants whose floating-point value at 60 or 120 digits has the wrong sign, or is an integer it is not.
#include "symbolic/certified.hpp"

#include <catch2/catch.hpp>

using namespace mathc;
using GiNaC::ex;
using GiNaC::numeric;
using GiNaC::pow;
using GiNaC::sqrt;

namespace {

ex const two = 2, eleven = 11;
/// (1 + sqrt(2)*10^-150)^(10^150 + 1/2), about exp(sqrt(2)) = 4.11325; CLN at 120 digits takes it for 1.
ex const big_power =
    pow(1 + sqrt(two) / pow(ex(10), 150), pow(ex(10), 150) + numeric(1, 2));

}  // namespace

TEST_CASE("sign_of: rationals exactly, others by balls", "[symbolic][certified]") {
  CHECK(sym::sign_of(numeric(-1, 3)) == -1);
  CHECK(sym::sign_of(0) == 0);
  CHECK(sym::sign_of(-pow(ex(10), -400)) == -1);  // a double would say -0.0
  CHECK(sym::sign_of(big_power - 2) == 1);
  CHECK(sym::sign_of(big_power - 5) == -1);
  CHECK(sym::sign_of(sqrt(two) - numeric(14142135623730951, 10000000000000000)) == -1);
  // (sqrt(2)-1)^200 is about 4e-77, and a + b*sqrt(2) with a, b near 1e76 when expanded.
  CHECK(sym::sign_of(pow(sqrt(two) - 1, 200)) == 1);
  CHECK(sym::sign_of(GiNaC::expand(pow(sqrt(two) - 1, 200))) == 1);
  CHECK(sym::sign_of(GiNaC::Pi - numeric(355, 113)) == -1);
}

TEST_CASE("sign_of: a 0 is shown 0 only exactly", "[symbolic][certified]") {
  CHECK(sym::sign_of(sqrt(ex(8)) / 2 - sqrt(two)) == 0);
  CHECK(sym::sign_of(sqrt(3 + 2 * sqrt(two)) - 1 - sqrt(two)) == 0);
  CHECK(sym::sign_of(pow(10, 45) * (pow(GiNaC::cos(ex(2)), 2) + pow(GiNaC::sin(ex(2)), 2) - 1)) == 0);
  CHECK(sym::sign_of(GiNaC::cos(GiNaC::Pi / 5) - (1 + sqrt(ex(5))) / 4) == 0);
  // 1e-400 away from a 0 is not 0.
  CHECK(sym::sign_of(sqrt(ex(8)) / 2 - sqrt(two) + pow(ex(10), -400)) == 1);
}

TEST_CASE("sign_of: what it cannot decide is undecided", "[symbolic][certified]") {
  GiNaC::symbol k("k");
  CHECK_FALSE(sym::sign_of(k + 1));                         // symbols
  CHECK_FALSE(sym::sign_of(ex(numeric(0.5))));               // an inexact float
  CHECK_FALSE(sym::sign_of(GiNaC::Euler - numeric(1, 2)));  // a constant neither reading knows
  CHECK_FALSE(sym::sign_of(sqrt(ex(-2))));                  // not real
  CHECK(sym::sign_of(sqrt(ex(-2)) * sqrt(ex(-2)) + 3) == 1);  // complex on the way, real at the end
}

TEST_CASE("is_zero_constant: real and complex", "[symbolic][certified]") {
  CHECK(sym::is_zero_constant(GiNaC::I * GiNaC::I + 1) == true);
  CHECK(sym::is_zero_constant(sqrt(ex(-4)) - 2 * GiNaC::I) == true);
  CHECK(sym::is_zero_constant(big_power - 1) == false);
  CHECK(sym::is_zero_constant(GiNaC::exp(GiNaC::I * GiNaC::Pi) + 1) == true);
  CHECK_FALSE(sym::is_zero_constant(GiNaC::symbol("k")));
}

TEST_CASE("decide_integer: an index is an integer exactly or not at all", "[symbolic][certified]") {
  using kind = sym::integer_decision::kind;
  // ((1+sqrt(11))*(sqrt(11)-1) - 10)*2^60 + 1 is 1; a double reads the bracket as 1.8e-15.
  sym::integer_decision const one = sym::decide_integer(((1 + sqrt(eleven)) * (sqrt(eleven) - 1) - 10) * pow(2, 60) + 1);
  CHECK(one.what == kind::integer);
  CHECK(one.value == 1);
  CHECK(sym::decide_integer(1 + pow(ex(10), -20)).what == kind::not_integer);
  CHECK(sym::decide_integer(sqrt(two) * sqrt(ex(8))).value == 4);
  CHECK(sym::decide_integer(big_power).what == kind::not_integer);
  sym::integer_decision const large = sym::decide_integer(pow(ex(10), 30) + sqrt(ex(9)));
  CHECK(large.what == kind::integer);
  CHECK(large.value == numeric("1000000000000000000000000000003"));
  CHECK(sym::decide_integer(numeric(7, 2)).what == kind::not_integer);
  CHECK(sym::decide_integer(GiNaC::Euler).what == kind::undecided);
}

TEST_CASE("decisions remembered: each constant keeps its own answer, asked again and among others", "[symbolic][certified]") {
  using kind = sym::integer_decision::kind;
  // Constants alike in shape and close in value, each asked three times over, interleaved: an answer remembered
  // for the wrong constant (a hash, a rounded value as the key) shows as a wrong sign, zero or integer.
  ex const zero = sqrt(ex(8)) / 2 - sqrt(two), above = zero + pow(ex(10), -400), below = zero - pow(ex(10), -400);
  ex const near_one = (sqrt(pow(ex(10), 300) + 1) - pow(ex(10), 150)) * 2 * pow(ex(10), 150);  // 1 - 2.5e-301
  ex const four = sqrt(two) * sqrt(ex(8));
  for (int round = 0; round < 3; ++round) {
    CHECK(sym::sign_of(zero) == 0);
    CHECK(sym::sign_of(above) == 1);
    CHECK(sym::sign_of(below) == -1);
    CHECK(sym::is_zero_constant(zero) == true);
    CHECK(sym::is_zero_constant(above) == false);
    CHECK(sym::decide_integer(near_one).what == kind::not_integer);
    CHECK(sym::decide_integer(four).value == 4);
    CHECK(sym::decide_integer(four + pow(ex(10), -400)).what == kind::not_integer);
  }
}

TEST_CASE("to_double and approximate: from a ball, never from evalf()", "[symbolic][certified]") {
  REQUIRE(sym::to_double(big_power));
  CHECK(*sym::to_double(big_power) == Approx(4.1132503787829275).epsilon(1e-15));
  CHECK(sym::approximate(big_power) == "4.11325");
  CHECK(sym::to_double(sqrt(two)) == Approx(1.4142135623730951));
  CHECK_FALSE(sym::to_double(pow(ex(10), 400)));  // past a double's range
  CHECK(sym::approximate(pow(ex(10), 400) * 3) == "3.00000e+400");
}

TEST_CASE("without_zero_coefficients: a term whose coefficient is exactly 0 goes", "[symbolic][certified]") {
  GiNaC::symbol u("u"), v("v");
  ex const zero = sqrt(3 + 2 * sqrt(two)) - 1 - sqrt(two);
  CHECK(sym::without_zero_coefficients(u * zero).is_zero());
  CHECK((sym::without_zero_coefficients(u * zero + v * sqrt(two) + 1) - (v * sqrt(two) + 1)).expand().is_zero());
  CHECK((sym::without_zero_coefficients(u * u - 2 * v) - (u * u - 2 * v)).is_zero());
}
