// SPDX-License-Identifier: GPL-2.0-or-later
// tests/core/lanes_test.cpp: the numeric backend's columns of lanes (core/lane_column.hpp): real until a lane is
// complex, and the same numbers as complex arithmetic; and the backend's products over whole columns against
// core's, lane by lane.
#include "core/cb.hpp"
#include "core/hamilton.hpp"
#include "core/lane_column.hpp"
#include "core/numeric_backend.hpp"

#include <catch2/catch.hpp>

using namespace mathc::num;
using complex = std::complex<double>;

TEST_CASE("lanes: real stay real, and complex ones compute as std::complex does", "[core][lanes]") {
  lane_column const a(Eigen::ArrayXd(Eigen::Vector3d(1, -2, 0.5)));
  lane_column const b = lane_column::constant(3, complex(2, 0));
  CHECK((a * b).is_real());
  CHECK((a + b)(1) == complex(0, 0));
  CHECK((a - b)(2) == complex(-1.5, 0));
  lane_column const z = lane_column::constant(3, complex(0, 1));
  CHECK(!z.is_real());
  CHECK((a * z)(1) == complex(0, -2));
  CHECK((z * z)(0) == complex(-1, 0));
  CHECK((a - z)(2) == complex(0.5, -1));
  CHECK(conjugate(a + z)(0) == complex(1, -1));
  CHECK(abs2(a + z)(1) == 5);
  lane_column c(3);
  c.set(1, complex(4, 0));
  CHECK(c.is_real());
  c.set(2, complex(0, -3));
  CHECK(!c.is_real());
  CHECK(c(1) == complex(4, 0));
  CHECK(c(2) == complex(0, -3));
  CHECK(lane_column::of(c.to_complex())(2) == complex(0, -3));
  CHECK(lane_column::of(Eigen::ArrayXcd::Constant(2, complex(5, 0))).is_real());
}

TEST_CASE("lanes: the backend's products over columns are core's lane by lane", "[core][lanes]") {
  Eigen::Index const n = 5;
  numeric_backend const backend(n);
  auto quaternion = [&](double seed, bool complex_kind) {
    numeric_backend::quat4 q;
    for (int k = 0; k < 4; ++k) {
      Eigen::ArrayXd re = Eigen::ArrayXd::LinSpaced(n, seed + k, seed - 2 * k), im = re.reverse() / 3;
      q[k] = complex_kind ? lane_column(re, im) : lane_column(re);
    }
    return q;
  };
  for (bool const complex_kind : {false, true})
    for (mathc::quat_mode const mode : {mathc::quat_mode::standard, mathc::quat_mode::dual}) {
      auto const u = quaternion(1.5, complex_kind), v = quaternion(-0.25, complex_kind);
      auto const h = backend.hamilton(u, v, complex_kind, mode), p = backend.cb(u, v, complex_kind, mode);
      auto const c = backend.conj(u, complex_kind);
      CHECK(h[0].is_real() == !complex_kind);
      for (Eigen::Index t = 0; t < n; ++t) {
        cquat const a(u[0](t), u[1](t), u[2](t), u[3](t)), b(v[0](t), v[1](t), v[2](t), v[3](t));
        cquat const want_h =
            complex_kind ? hamilton(a, b, mode) : hamilton(quat(a.real()), quat(b.real())).cast<complex>();
        cquat const want_p = complex_kind ? cb(a, b, mode) : cb(quat(a.real()), quat(b.real())).cast<complex>();
        cquat const want_c = complex_kind ? conj(a) : conj(quat(a.real())).cast<complex>();
        for (int k = 0; k < 4; ++k) {
          CHECK(h[k](t) == want_h[k]);
          CHECK(p[k](t) == want_p[k]);
          CHECK(c[k](t) == want_c[k]);
        }
      }
    }
}
