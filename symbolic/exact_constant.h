/* SPDX-License-Identifier: GPL-2.0-or-later */
/* symbolic/exact_constant.h: Calcium's exact numbers behind a C interface. Calcium's headers are C that a C++
 * compiler refuses (void* conversions), so symbolic/certified.cpp hands a constant over as a postfix program of
 * the steps below and reads back Calcium's answer. */
#ifndef MATHC_SYMBOLIC_EXACT_CONSTANT_H
#define MATHC_SYMBOLIC_EXACT_CONSTANT_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

enum mathc_exact_op {
  MATHC_EXACT_RATIONAL, /* push numerator/denominator, decimal texts */
  MATHC_EXACT_PI,
  MATHC_EXACT_I,
  MATHC_EXACT_ADD,   /* pop `count` values, push their sum */
  MATHC_EXACT_MUL,   /* pop `count` values, push their product */
  MATHC_EXACT_POW,   /* pop exponent, then base; push base^exponent (the principal value) */
  MATHC_EXACT_SIN, MATHC_EXACT_COS, MATHC_EXACT_TAN, MATHC_EXACT_EXP, MATHC_EXACT_LOG, MATHC_EXACT_ATAN,
  MATHC_EXACT_ABS, MATHC_EXACT_SINH, MATHC_EXACT_COSH
};

struct mathc_exact_step {
  enum mathc_exact_op op;
  size_t count;
  const char* numerator;
  const char* denominator;
};

enum mathc_exact_answer { MATHC_EXACT_UNKNOWN = -2, MATHC_EXACT_NO = 0, MATHC_EXACT_YES = 1 };

/* Whether the program's value is 0: YES, NO, or UNKNOWN (Calcium could not decide, or the program is
 * malformed, or a step is undefined, as 1/0). `precision_limit` bounds Calcium's numerical evaluation, in bits. */
enum mathc_exact_answer mathc_exact_is_zero(const struct mathc_exact_step* steps, size_t n, long precision_limit);

/* The sign of a real value: writes -1, 0 or 1 to *sign and returns YES; UNKNOWN when it is not shown real or
 * no sign is decided. */
enum mathc_exact_answer mathc_exact_sign(const struct mathc_exact_step* steps, size_t n, long precision_limit,
                                         int* sign);

#ifdef __cplusplus
}
#endif

#endif
