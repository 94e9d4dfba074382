/* SPDX-License-Identifier: GPL-2.0-or-later */
/* proofs/conform/mathc_conform.h: the C interface of a plugin that `mathc-verify conform --plugin LIB.so`
 * holds against the reference (docs/conform.md). Installed as <mathc/mathc_conform.h>.
 *
 * A plugin exports any subset of the functions below; conform tests those it finds and says which it did not.
 * Every function returns 0 when it wrote a value and anything else for "undefined here" (the inverse of 0, say).
 *
 *   A real quaternion   const double a[4]: a[0] + a[1] i + a[2] j + a[3] k, as Math-c writes [a b c d]. A plugin
 *                       whose storage is another order is seen as such: conform's table of conventions says so.
 *   A complex one       const double a[8]: the real parts Ar, then the imaginary parts Ai, each scalar first.
 *   mode                0 for Math-c's default mode, 1 for the dual mode (QuaternionMode).
 *
 * Each function may also come batched, with the suffix _n: n inputs laid end to end (a + 4*t is input t), n
 * results likewise, and status[t] the return value for input t. The batched form is called when it is there.
 * Including this header checks a plugin's signatures against these declarations. */
#ifndef MATHC_CONFORM_H
#define MATHC_CONFORM_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define MATHC_CONFORM_DECLARE(name, params, batched_params) \
  int mathc_##name params;                                  \
  void mathc_##name##_n batched_params;

/* Real quaternions. */
MATHC_CONFORM_DECLARE(hamilton, (const double a[4], const double b[4], double r[4]),
                      (size_t n, const double* a, const double* b, double* r, int* status))
MATHC_CONFORM_DECLARE(cb, (const double a[4], const double b[4], double r[4]),
                      (size_t n, const double* a, const double* b, double* r, int* status))
MATHC_CONFORM_DECLARE(conj, (const double a[4], double r[4]), (size_t n, const double* a, double* r, int* status))
MATHC_CONFORM_DECLARE(qinv, (const double a[4], double r[4]), (size_t n, const double* a, double* r, int* status))
MATHC_CONFORM_DECLARE(cinv, (const double a[4], double r[4]), (size_t n, const double* a, double* r, int* status))
MATHC_CONFORM_DECLARE(unitV, (const double a[4], double r[4]), (size_t n, const double* a, double* r, int* status))
MATHC_CONFORM_DECLARE(sumsq, (const double a[4], double* r), (size_t n, const double* a, double* r, int* status))
MATHC_CONFORM_DECLARE(dot, (const double a[4], const double b[4], double* r),
                      (size_t n, const double* a, const double* b, double* r, int* status))

/* Complex quaternions. */
MATHC_CONFORM_DECLARE(chamilton, (const double a[8], const double b[8], int mode, double r[8]),
                      (size_t n, const double* a, const double* b, int mode, double* r, int* status))
MATHC_CONFORM_DECLARE(ccb, (const double a[8], const double b[8], int mode, double r[8]),
                      (size_t n, const double* a, const double* b, int mode, double* r, int* status))
MATHC_CONFORM_DECLARE(cqinv, (const double a[8], int mode, double r[8]),
                      (size_t n, const double* a, int mode, double* r, int* status))
MATHC_CONFORM_DECLARE(det, (const double a[8], double r[4]), (size_t n, const double* a, double* r, int* status))

#undef MATHC_CONFORM_DECLARE

#ifdef __cplusplus
}
#endif

#endif
