// SPDX-License-Identifier: GPL-2.0-or-later
// tests/core/examples_test.cpp: every numeric example of the Math-c page (docs/algebra.md),
// reproduced through the C++ API value by value. The printed values come from rounded inputs, so they are
// compared to 5 significant digits, and near-zero residues with an absolute tolerance.
#include "core/cb.hpp"
#include "core/hamilton.hpp"
#include "core/inverse.hpp"
#include "core/norm.hpp"
#include "tests/support/printers.hpp"

#include <Eigen/LU>
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace mathc::num;

namespace {

double const pi = std::acos(-1.0);

/// True when `got` equals the page's `printed` value to 5 significant digits; a printed 0 (or a residue such
/// as -1.11022e-16) is compared with the absolute tolerance `zero`.
bool matches_printed(double got, double printed, double zero) {
  return std::abs(got - printed) <= std::max(1e-5 * std::abs(printed), zero);
}

void check_printed(const quat& got, const std::vector<double>& printed, double zero = 1e-5) {
  INFO("got " << format_quat(got));
  for (int k = 0; k < 4; ++k) {
    CAPTURE(k, printed[k]);
    CHECK(matches_printed(got[k], printed[k], zero));
  }
}

void check_printed(const cquat& got, const std::vector<complex>& printed, double zero = 1e-5) {
  INFO("got " << format_quat(got));
  for (int k = 0; k < 4; ++k) {
    CAPTURE(k, printed[k]);
    CHECK(matches_printed(got[k].real(), printed[k].real(), zero));
    CHECK(matches_printed(got[k].imag(), printed[k].imag(), zero));
  }
}

/// `cos(t) <-> sin(t)*[nx ny nz]`.
quat rotor(double degrees, double nx, double ny, double nz) {
  double const t = degrees * pi / 180;
  return quat(std::cos(t), std::sin(t) * nx, std::sin(t) * ny, std::sin(t) * nz);
}

/// The IK example's inputs: bones k1 = 3, k2 = 5, target r = [2 4 3 0], normal (11, 2, -10)/15 as the page
/// prints it rounded, `[0.666667 0.133333 0.733333]` = [-nz ny nx].
struct ik_example {
  double k1 = 3, k2 = 5;
  quat r{2, 4, 3, 0};
  quat d{sumsq(r), 0, 0, 0};
  double area = heronf(k1, k2, std::sqrt(d[0]));
  quat s{k1 * k1 - k2 * k2, 4 * area * 0.666667, 4 * area * 0.133333, 4 * area * 0.733333};
};

}  // namespace

TEST_CASE("CB rotation: V*θ*θ rotates V=[1.2 3.4 4.2] by 60 degrees", "[core][cb][example]") {
  quat const theta = rotor(30, -0.3925, 0.5607, 0.7290);
  check_printed(theta, {0.866025, -0.19625, 0.28035, 0.3645});
  quat const v(1.2, 3.4, 4.2, 0);

  SECTION("the intermediate V*θ has a non-zero fourth element") {
    check_printed(cb(v, theta), {1.54945, 1.64909, 4.54019, 2.21484});
  }
  SECTION("V*θ*θ is (V*θ)*θ") { check_printed(cb(cb(v, theta), theta), {3.09838, 0.698263, 4.53328, 0}, 1e-12); }
}

TEST_CASE("quaternion rotation: q^V^q° rotates V=[0 1.2 3.4 4.2] by 60 degrees", "[core][hamilton][example]") {
  quat const q = rotor(30, 0.7290, 0.5607, 0.3925);
  check_printed(q, {0.866025, 0.3645, 0.28035, 0.19625});
  quat const v(0, 1.2, 3.4, 4.2);
  quat const rotated = hamilton(q, hamilton(v, conj(q)));
  check_printed(rotated, {-1.11022e-16, 3.09838, 0.698263, 4.53328}, 1e-14);
}

TEST_CASE("single-angle rotation: V(0) = -dot(q(1:3),V(1:3))/(1+q(0)), then V^q°", "[core][hamilton][example]") {
  quat const q = rotor(60, 0.7290, 0.5607, 0.3925);
  check_printed(q, {0.5, 0.631333, 0.48558, 0.339915});
  quat v(0, 1.2, 3.4, 4.2);
  v[0] = -q.tail<3>().dot(v.tail<3>()) / (1 + q[0]);
  check_printed(v, {-2.55748, 1.2, 3.4, 4.2});
  check_printed(hamilton(v, conj(q)), {2.55748, 3.09835, 0.698162, 4.53316});
}

TEST_CASE("IK, CB form: B1, B2 = 0.5*(qinv(x0*r)^d +- qinv(x0*r)^s)", "[core][inverse][example]") {
  ik_example const ik;
  quat const left = qinv(cb(x0(), ik.r));

  SECTION("solution 1, with s") {
    check_printed(quat(0.5 * (hamilton(left, ik.d) + hamilton(left, ik.s))), {-1.11575, 2.69858, -0.687605, 0});
    check_printed(quat(0.5 * (hamilton(left, ik.d) - hamilton(left, ik.s))), {3.11575, 1.30142, 3.6876, 0});
  }
  SECTION("solution 2, with s°") {
    check_printed(quat(0.5 * (hamilton(left, ik.d) + hamilton(left, conj(ik.s)))), {2.0123, -0.905473, 2.03243, 0});
    check_printed(quat(0.5 * (hamilton(left, ik.d) - hamilton(left, conj(ik.s)))), {-0.012297, 4.90547, 0.967568, 0});
  }
}

TEST_CASE("IK, complex default-mode form: cB = qinv(cR)^cD", "[core][inverse][cquat][example]") {
  ik_example const ik;
  complex const i(0, 1);
  cquat const xr = cb(x0(), ik.r).cast<complex>();
  cquat const c_r = xr + i * xr;
  auto const mode = mathc::quat_mode::standard;

  SECTION("solution 1, cD = s + 1i*d") {
    cquat const c_d = ik.s.cast<complex>() + i * ik.d.cast<complex>();
    check_printed(hamilton(qinv(c_r, mode), c_d, mode),
                  {{-1.11575, 3.11575}, {2.69858, 1.30142}, {-0.687605, 3.6876}, {0, 0}});
  }
  SECTION("solution 2, cD = s' + 1i*d") {
    cquat const c_d = conj(ik.s).cast<complex>() + i * ik.d.cast<complex>();
    check_printed(hamilton(qinv(c_r, mode), c_d, mode),
                  {{2.0123, -0.012297}, {-0.905473, 4.90547}, {2.03243, 0.967568}, {0, 0}});
  }
}

TEST_CASE("2D IK with complex matrices: cB = inv(M)*cD", "[core][example]") {
  complex const i(0, 1);
  Eigen::Matrix2cd m;
  m << complex(4, -6), complex(4, -6), complex(4, -6), complex(-4, 6);
  double const area = heronf(3, 5, std::sqrt(52.0));
  CHECK(area == Approx(6.0));

  Eigen::Vector2cd const d1(52, 9.0 - 25.0 + 4.0 * i * area), d2(52, 9.0 - 25.0 - 4.0 * i * area);
  Eigen::Vector2cd const b1 = m.inverse() * d1, b2 = m.inverse() * d2;
  CAPTURE(b1, b2);
  CHECK(matches_printed(b1[0].real(), 0, 1e-12));
  CHECK(matches_printed(b1[0].imag(), 3, 0));
  CHECK(matches_printed(b1[1].real(), 4, 0));
  CHECK(matches_printed(b1[1].imag(), 3, 0));
  CHECK(matches_printed(b2[0].real(), 2.76923, 0));
  CHECK(matches_printed(b2[0].imag(), 1.15385, 0));
  CHECK(matches_printed(b2[1].real(), 1.23077, 0));
  CHECK(matches_printed(b2[1].imag(), 4.84615, 0));
}
