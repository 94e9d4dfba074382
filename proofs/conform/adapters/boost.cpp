// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/conform/adapters/boost.cpp: `conform --adapter boost`, Boost.Math's boost::math::quaternion<double>
// behind the plugin interface, built from (a, b, c, d) with a the real part, as its constructor takes them. Boost
// has no dot product; its norm() is the squared norm (the Cayley norm), which is what sumsq is.
#include "proofs/conform/mathc_conform.h"

#include <boost/math/quaternion.hpp>

namespace {

using quaternion = boost::math::quaternion<double>;

quaternion in(const double* a) { return quaternion(a[0], a[1], a[2], a[3]); }

int out(const quaternion& q, double* r) {
  r[0] = q.R_component_1();
  r[1] = q.R_component_2();
  r[2] = q.R_component_3();
  r[3] = q.R_component_4();
  return 0;
}

}  // namespace

extern "C" {

int mathc_hamilton(const double a[4], const double b[4], double r[4]) { return out(in(a) * in(b), r); }

int mathc_conj(const double a[4], double r[4]) { return out(boost::math::conj(in(a)), r); }

int mathc_qinv(const double a[4], double r[4]) { return out(1.0 / in(a), r); }

int mathc_unitV(const double a[4], double r[4]) { return out(in(a) / boost::math::abs(in(a)), r); }

int mathc_sumsq(const double a[4], double* r) {
  *r = boost::math::norm(in(a));
  return 0;
}

}  // extern "C"
