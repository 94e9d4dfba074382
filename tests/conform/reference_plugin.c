/* SPDX-License-Identifier: GPL-2.0-or-later */
/* tests/conform/reference_plugin.c: the operators of docs/algebra.md written once more, in plain C, as a user's
 * plugin would be; built as several plugins, each with one deliberate bug or none (tests/conform/CMakeLists.txt):
 *
 *   BUG_SIGN       hamilton's j component with one term of the wrong sign
 *   BUG_LARGE_K    hamilton drops a term once |b[3]|, the k component of the right factor, is above 1e6
 *   BUG_NULL       qinv(0) is 0 (status 0) instead of "undefined"
 *   BUG_ORDER      hamilton with the scalar stored last, (x, y, z, w), as Eigen stores it
 *   BUG_CRASH      qinv(0) writes through a null pointer
 *   BUG_HANG       cb never returns when both arguments' scalars are 0
 *   ONLY_HAMILTON  exports mathc_hamilton (and mathc_hamilton_n) and nothing else; with BUG_LARGE_K too, the
 *                  plugin of the issue: only the product, wrong only for large k
 */
#include "proofs/conform/mathc_conform.h"

#include <math.h>
#include <string.h>

static void hamilton4(const double* u, const double* v, double* r) {
  double out[4];
  out[0] = u[0] * v[0] - u[1] * v[1] - u[2] * v[2] - u[3] * v[3];
  out[1] = u[0] * v[1] + u[1] * v[0] + u[2] * v[3] - u[3] * v[2];
#ifdef BUG_SIGN
  out[2] = u[0] * v[2] - u[1] * v[3] + u[2] * v[0] - u[3] * v[1];
#else
  out[2] = u[0] * v[2] - u[1] * v[3] + u[2] * v[0] + u[3] * v[1];
#endif
  out[3] = u[0] * v[3] + u[1] * v[2] - u[2] * v[1] + u[3] * v[0];
#ifdef BUG_LARGE_K
  if (fabs(v[3]) > 1e6) out[0] = u[0] * v[0] - u[1] * v[1] - u[2] * v[2];
#endif
  memcpy(r, out, sizeof out);
}

int mathc_hamilton(const double a[4], const double b[4], double r[4]) {
#ifdef BUG_ORDER
  double u[4] = {a[3], a[0], a[1], a[2]}, v[4] = {b[3], b[0], b[1], b[2]}, w[4];
  hamilton4(u, v, w);
  r[0] = w[1], r[1] = w[2], r[2] = w[3], r[3] = w[0];
#else
  hamilton4(a, b, r);
#endif
  return 0;
}

void mathc_hamilton_n(size_t n, const double* a, const double* b, double* r, int* status) {
  for (size_t t = 0; t < n; ++t) status[t] = mathc_hamilton(a + 4 * t, b + 4 * t, r + 4 * t);
}

#ifndef ONLY_HAMILTON

static double sumsq4(const double* u) { return u[0] * u[0] + u[1] * u[1] + u[2] * u[2] + u[3] * u[3]; }

/* The largest magnitude, rounded up to a power of two: scaling by it is exact, and keeps sumsq in range. */
static double scale4(const double* u) {
  double m = 0;
  for (int k = 0; k < 4; ++k) m = fabs(u[k]) > m ? fabs(u[k]) : m;
  if (m == 0) return 0;
  int e;
  frexp(m, &e);
  return ldexp(1.0, e);
}

/* U*V = (x0*V)^(U*x0) written out (docs/algebra.md, "The CB product"). */
static void cb4(const double* u, const double* v, double* r) {
  double out[4];
  out[0] = u[0] * v[0] + u[1] * v[1] + u[2] * v[2] + u[3] * v[3];
  out[1] = u[1] * v[0] - u[0] * v[1] + u[3] * v[2] - u[2] * v[3];
  out[2] = u[2] * v[0] - u[0] * v[2] + u[1] * v[3] - u[3] * v[1];
  out[3] = u[0] * v[3] - u[3] * v[0] - u[2] * v[1] + u[1] * v[2];
  memcpy(r, out, sizeof out);
}

int mathc_cb(const double a[4], const double b[4], double r[4]) {
#ifdef BUG_HANG
  for (volatile int spin = 1; spin && a[0] == 0 && b[0] == 0;) {
  }
#endif
  cb4(a, b, r);
  return 0;
}

int mathc_conj(const double a[4], double r[4]) {
  r[0] = a[0], r[1] = -a[1], r[2] = -a[2], r[3] = -a[3];
  return 0;
}

/* sign 1: qinv, conj(U)/sumsq(U); sign -1 in the last component: cinv, [a b c -d]/sumsq(U). */
static int inverse4(const double* a, double* r, int cinv) {
  double const s = scale4(a);
#ifdef BUG_NULL
  if (s == 0 && !cinv) {
    r[0] = r[1] = r[2] = r[3] = 0;
    return 0;
  }
#endif
#ifdef BUG_CRASH
  if (s == 0) *(volatile int*)0 = 0;
#endif
  if (s == 0) return 1;
  double u[4] = {a[0] / s, a[1] / s, a[2] / s, a[3] / s};
  double const n = sumsq4(u) * s;
  r[0] = u[0] / n;
  r[1] = (cinv ? u[1] : -u[1]) / n;
  r[2] = (cinv ? u[2] : -u[2]) / n;
  r[3] = -u[3] / n;
  return 0;
}

int mathc_qinv(const double a[4], double r[4]) { return inverse4(a, r, 0); }
int mathc_cinv(const double a[4], double r[4]) { return inverse4(a, r, 1); }

int mathc_unitV(const double a[4], double r[4]) {
  double const s = scale4(a);
  if (s == 0) return 1;
  double u[4] = {a[0] / s, a[1] / s, a[2] / s, a[3] / s};
  double const n = sqrt(sumsq4(u));
  for (int k = 0; k < 4; ++k) r[k] = u[k] / n;
  return 0;
}

int mathc_sumsq(const double a[4], double* r) {
  *r = sumsq4(a);
  return 0;
}

int mathc_dot(const double a[4], const double b[4], double* r) {
  *r = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  return 0;
}

/* Complex quaternions, A = Ar + i*Ai: (Ar + i Ai) p (Br + i Bi) = Ar p Br - Ai p Bi + i (Ar p Bi + Ai p Br), the
 * term Ai p Bi dropped in the dual mode, where i*i = 0. */
typedef void (*product4)(const double*, const double*, double*);

static void complexify(product4 p, const double* a, const double* b, int mode, double* r) {
  double rr[4], ii[4], ri[4], ir[4];
  p(a, b, rr);
  p(a + 4, b + 4, ii);
  p(a, b + 4, ri);
  p(a + 4, b, ir);
  for (int k = 0; k < 4; ++k) {
    r[k] = mode == 1 ? rr[k] : rr[k] - ii[k];
    r[k + 4] = ri[k] + ir[k];
  }
}

int mathc_chamilton(const double a[8], const double b[8], int mode, double r[8]) {
  complexify(hamilton4, a, b, mode, r);
  return 0;
}

int mathc_ccb(const double a[8], const double b[8], int mode, double r[8]) {
  complexify(cb4, a, b, mode, r);
  return 0;
}

/* det(A) = Ai° ^ Ar + Ar° ^ Ai. */
int mathc_det(const double a[8], double r[4]) {
  double ci[4], cr[4], x[4], y[4];
  mathc_conj(a + 4, ci);
  mathc_conj(a, cr);
  hamilton4(ci, a, x);
  hamilton4(cr, a + 4, y);
  for (int k = 0; k < 4; ++k) r[k] = x[k] + y[k];
  return 0;
}

/* default: qinv(det(A)) ^ (Ai° - i Ar°); dual: qinv(Ar) - i (qinv(Ar) ^ Ai ^ qinv(Ar)). */
int mathc_cqinv(const double a[8], int mode, double r[8]) {
  double d[4], q[4], c[4], t[4];
  if (mode == 1) {
    if (mathc_qinv(a, q)) return 1;
    hamilton4(q, a + 4, t);
    hamilton4(t, q, c);
    for (int k = 0; k < 4; ++k) r[k] = q[k], r[k + 4] = -c[k];
    return 0;
  }
  mathc_det(a, d);
  if (mathc_qinv(d, q)) return 1;
  mathc_conj(a + 4, c);
  hamilton4(q, c, r);
  mathc_conj(a, c);
  hamilton4(q, c, t);
  for (int k = 0; k < 4; ++k) r[k + 4] = -t[k];
  return 0;
}

#endif
