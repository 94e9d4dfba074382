// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/conform/adapters/eigen.cpp: `conform --adapter eigen`, Eigen's Eigen::Quaterniond behind the plugin
// interface. Each array is mapped as Eigen stores a quaternion, (x, y, z, w), so the table of conventions shows
// Eigen's own layout; a user who converts to Math-c's order would pass w x y z through the constructor instead.
#include "proofs/conform/mathc_conform.h"

#include <Eigen/Geometry>

namespace {

Eigen::Map<const Eigen::Quaterniond> in(const double* a) { return Eigen::Map<const Eigen::Quaterniond>(a); }

int out(const Eigen::Quaterniond& q, double* r) {
  Eigen::Map<Eigen::Quaterniond> result(r);
  result = q;
  return 0;
}

}  // namespace

extern "C" {

int mathc_hamilton(const double a[4], const double b[4], double r[4]) { return out(in(a) * in(b), r); }

void mathc_hamilton_n(size_t n, const double* a, const double* b, double* r, int* status) {
  for (size_t t = 0; t < n; ++t) status[t] = mathc_hamilton(a + 4 * t, b + 4 * t, r + 4 * t);
}

int mathc_conj(const double a[4], double r[4]) { return out(in(a).conjugate(), r); }

int mathc_qinv(const double a[4], double r[4]) {
  return out(in(a).inverse(), r);  // Eigen returns 0 for 0
}

int mathc_unitV(const double a[4], double r[4]) { return out(in(a).normalized(), r); }

int mathc_sumsq(const double a[4], double* r) {
  *r = in(a).squaredNorm();
  return 0;
}

int mathc_dot(const double a[4], const double b[4], double* r) {
  *r = in(a).dot(in(b));
  return 0;
}

}  // extern "C"
