// SPDX-License-Identifier: GPL-2.0-or-later
// tests/symbolic/differential_test.cpp: every operator through both backends. Each symbolic result is built once
// over symbols, then at each random point the exact values of the doubles are substituted, evaluated and rounded
// to double, and compared with the numeric core's result at the same doubles. The two were written separately
// from docs/algebra.md, so a wrong formula must be written twice to pass.
#include "core/approx.hpp"
#include "core/cb.hpp"
#include "core/det.hpp"
#include "core/format.hpp"
#include "core/hamilton.hpp"
#include "core/inverse.hpp"
#include "core/norm.hpp"
#include "symbolic/cb.hpp"
#include "symbolic/det.hpp"
#include "symbolic/hamilton.hpp"
#include "symbolic/inverse.hpp"
#include "symbolic/norm.hpp"
#include "symbolic/quat.hpp"
#include "tests/support/random.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>

namespace sym = mathc::sym;
namespace num = mathc::num;
using mathc::quat_mode;
using mathc::test::random_source;

namespace {

int const trials = 1000;
double const rel = 1e-12;

/// The values of the variables at one random point: quats U V, cquats A B, reals x a b c (a b c a triangle's
/// sides), complex z.
struct point {
  num::quat u, v;
  num::cquat a, b;
  double x, side_a, side_b, side_c;
  num::complex z;
};

point draw(random_source& rng) {
  point p;
  p.u = rng.quat();
  p.v = rng.quat();
  p.a = rng.cquat();
  p.b = rng.cquat();
  p.x = rng.real();
  p.z = rng.complex();
  // Sides a, b >= 0.1 and c strictly between |a-b| and a+b, kept 5% away from either end: a valid, not degenerate
  // triangle. The fraction comes from a normal draw squeezed into (0, 1).
  p.side_a = 0.1 + std::abs(rng.real());
  p.side_b = 0.1 + std::abs(rng.real());
  double const t = 0.5 + std::atan(rng.real()) / M_PI;
  double const low = std::abs(p.side_a - p.side_b), high = p.side_a + p.side_b;
  p.side_c = low + (0.05 + 0.9 * t) * (high - low);
  return p;
}

GiNaC::exmap substitution(const point& p) {
  GiNaC::exmap m;
  sym::bind(m, "U", p.u);
  sym::bind(m, "V", p.v);
  sym::bind(m, "A", p.a);
  sym::bind(m, "B", p.b);
  sym::bind(m, "x", p.x);
  sym::bind(m, "a", p.side_a);
  sym::bind(m, "b", p.side_b);
  sym::bind(m, "c", p.side_c);
  sym::bind(m, "z", p.z);
  return m;
}

std::string describe(const point& p) {
  std::ostringstream out;
  out << "U = " << num::format_quat(p.u) << ", V = " << num::format_quat(p.v) << ", A = " << num::format_quat(p.a)
      << ", B = " << num::format_quat(p.b) << ", x = " << p.x << ", z = " << num::format_number(p.z) << ", [a b c] = ["
      << p.side_a << " " << p.side_b << " " << p.side_c << "]";
  return out.str();
}

// Every result as an Eigen vector, so that one is_approx (the norm of the difference) compares them all.
Eigen::Matrix<double, 1, 1> as_vector(double x) { return Eigen::Matrix<double, 1, 1>(x); }
Eigen::Matrix<num::complex, 1, 1> as_vector(num::complex z) { return Eigen::Matrix<num::complex, 1, 1>(z); }
const num::quat& as_vector(const num::quat& q) { return q; }
const num::cquat& as_vector(const num::cquat& q) { return q; }

std::string show(double x) { return num::format_number(x); }
std::string show(num::complex z) { return num::format_number(z); }
std::string show(const num::quat& q) { return num::format_quat(q); }
std::string show(const num::cquat& q) { return num::format_quat(q); }

/// The absolute floor of the comparison: a value that should be 0 is compared with 0, which a relative test never
/// accepts; 1e-12 of the inputs' size, since a difference of rounding is relative to the terms, not the result.
double floor_for(const point& p) {
  return 1e-12 * (1 + p.u.norm() * p.v.norm() + p.a.norm() * p.b.norm() + p.a.squaredNorm());
}

/// The condition number of an operation at a point: how much it may amplify the rounding of its inputs, 1 for
/// all but default-mode qinv.
double well_conditioned(const point&) { return 1; }

/// Default-mode qinv(A) = qinv(det(A)) ^ (Ai° - i*Ar°) divides by det(A)(0) = 2 dot(Ar,Ai), a sum that cancels:
/// its rounding error is about eps |Ar| |Ai| against a value |dot(Ar,Ai)|. (At --rng-seed 21 one point in 1000 has
/// dot(Ar,Ai) near 1e-4, and the core's doubles differ from the exact value by 2.6e-12: conditioning, not a bug.)
double qinv_default_condition(const point& p) {
  num::quat const ar = p.a.real(), ai = p.a.imag();
  return ar.norm() * ai.norm() / std::abs(ar.dot(ai));
}

/// At `trials` random points drawn from `salt`, the symbolic `expression` substituted and rounded equals
/// `numeric(point)` within rel * condition(point) and the floor. A mismatch prints the point, both values and the
/// seed.
template <class Expression, class Numeric, class Condition = double (*)(const point&)>
void check_agreement(std::uint32_t salt, const Expression& expression, Numeric numeric,
                     Condition condition = well_conditioned) {
  random_source rng(salt);
  CAPTURE(rng.seed());
  int mismatches = 0;
  double worst = 0;  // the largest relative difference, divided by the condition number
  for (int t = 0; t < trials; ++t) {
    point const p = draw(rng);
    auto const got = sym::to_numeric(sym::subs(expression, substitution(p)));
    auto const want = numeric(p);
    auto const& g = as_vector(got);
    auto const& w = as_vector(want);
    double const scale = std::max(g.norm(), w.norm()), kappa = condition(p);
    if (scale > 0) worst = std::max(worst, (g - w).norm() / scale / kappa);
    if (!num::is_approx(g, w, rel * kappa, floor_for(p))) {
      ++mismatches;
      if (mismatches <= 3)
        FAIL_CHECK("at trial " << t << ", " << describe(p) << ": symbolic " << show(got) << ", numeric " << show(want)
                               << ", relative difference " << (g - w).norm() / scale << " > " << rel << " * " << kappa
                               << " (the condition number)");
    }
  }
  INFO("worst relative difference " << worst << " (over the condition number), tolerance " << rel);
  CHECK(mismatches == 0);
}

sym::quat const u = sym::quat_symbols("U"), v = sym::quat_symbols("V");
sym::cquat const a = sym::cquat_symbols("A"), b = sym::cquat_symbols("B");

}  // namespace

TEST_CASE("differential: hamilton, U^V and A^B in both modes", "[symbolic][differential][hamilton]") {
  SECTION("real") {
    check_agreement(101, sym::hamilton(u, v), [](const point& p) { return num::hamilton(p.u, p.v); });
  }
  SECTION("default mode") {
    check_agreement(102, sym::hamilton(a, b, quat_mode::standard),
                    [](const point& p) { return num::hamilton(p.a, p.b, quat_mode::standard); });
  }
  SECTION("dual mode") {
    check_agreement(103, sym::hamilton(a, b, quat_mode::dual),
                    [](const point& p) { return num::hamilton(p.a, p.b, quat_mode::dual); });
  }
}

TEST_CASE("differential: cb, U*V and A*B in both modes", "[symbolic][differential][cb]") {
  SECTION("real") {
    check_agreement(111, sym::cb(u, v), [](const point& p) { return num::cb(p.u, p.v); });
  }
  SECTION("default mode") {
    check_agreement(112, sym::cb(a, b, quat_mode::standard),
                    [](const point& p) { return num::cb(p.a, p.b, quat_mode::standard); });
  }
  SECTION("dual mode") {
    check_agreement(113, sym::cb(a, b, quat_mode::dual),
                    [](const point& p) { return num::cb(p.a, p.b, quat_mode::dual); });
  }
}

TEST_CASE("differential: conj U° and A°, cconj cj(A)", "[symbolic][differential][hamilton]") {
  SECTION("real conj") {
    check_agreement(121, sym::conj(u), [](const point& p) { return num::conj(p.u); });
  }
  SECTION("complex conj") {
    check_agreement(122, sym::conj(a), [](const point& p) { return num::conj(p.a); });
  }
  SECTION("cconj") {
    check_agreement(123, sym::cconj(a), [](const point& p) { return num::cconj(p.a); });
  }
}

TEST_CASE("differential: qinv of a quat and of a cquat in both modes, cinv", "[symbolic][differential][inverse]") {
  SECTION("real qinv") {
    check_agreement(131, sym::qinv(u), [](const point& p) { return num::qinv(p.u); });
  }
  SECTION("default mode qinv") {
    check_agreement(
        132, sym::qinv(a, quat_mode::standard), [](const point& p) { return num::qinv(p.a, quat_mode::standard); },
        qinv_default_condition);
  }
  SECTION("dual mode qinv") {
    check_agreement(133, sym::qinv(a, quat_mode::dual), [](const point& p) { return num::qinv(p.a, quat_mode::dual); });
  }
  SECTION("cinv") {
    check_agreement(134, sym::cinv(u), [](const point& p) { return num::cinv(p.u); });
  }
}

TEST_CASE("differential: det(A)", "[symbolic][differential][det]") {
  check_agreement(141, sym::det(a), [](const point& p) { return num::det(p.a); });
}

TEST_CASE("differential: sumsq, dot, unitV and heronf", "[symbolic][differential][norm]") {
  SECTION("real sumsq") {
    check_agreement(151, sym::sumsq(u), [](const point& p) { return num::sumsq(p.u); });
  }
  SECTION("complex sumsq") {
    check_agreement(152, sym::sumsq(a), [](const point& p) { return num::sumsq(p.a); });
  }
  SECTION("real dot") {
    check_agreement(153, sym::dot(u, v), [](const point& p) { return num::dot(p.u, p.v); });
  }
  SECTION("complex dot") {
    check_agreement(154, sym::dot(a, b), [](const point& p) { return num::dot(p.a, p.b); });
  }
  SECTION("unitV of a quat") {
    check_agreement(155, sym::unit_v(u), [](const point& p) { return num::unit_v(p.u); });
  }
  SECTION("unitV of a cquat") {
    check_agreement(156, sym::unit_v(a), [](const point& p) { return num::unit_v(p.a); });
  }
  SECTION("unitV of a real") {
    check_agreement(157, sym::unit_v(GiNaC::ex(sym::symbol("x"))), [](const point& p) { return num::unit_v(p.x); });
  }
  SECTION("unitV of a complex") {
    check_agreement(158, sym::unit_v(sym::complex_symbol("z")), [](const point& p) { return num::unit_v(p.z); });
  }
  SECTION("heronf of a triangle") {
    check_agreement(159, sym::heronf(sym::symbol("a"), sym::symbol("b"), sym::symbol("c")),
                    [](const point& p) { return num::heronf(p.side_a, p.side_b, p.side_c); });
  }
}
