/* SPDX-License-Identifier: GPL-2.0-or-later */
/* symbolic/exact_constant.c: runs a postfix program (symbolic/exact_constant.h) on Calcium's stack of exact
 * numbers, in a context of its own, so that no cache of number fields grows across decisions. */
#include "symbolic/exact_constant.h"

#include <ca.h>
#include <ca_vec.h>
#include <flint/fmpz.h>

#include <stdlib.h>

/* The stack is as deep as the program is long. Returns 1 and leaves the value in `out`, or 0. */
static int run(ca_t out, const struct mathc_exact_step* steps, size_t n, ca_ctx_t ctx) {
  ca_ptr stack = n ? _ca_vec_init((slong)n, ctx) : NULL;
  size_t top = 0;
  int ok = 1;
  fmpz_t p, q;
  fmpz_init(p);
  fmpz_init(q);
  for (size_t k = 0; k < n && ok; ++k) {
    const struct mathc_exact_step* s = &steps[k];
    switch (s->op) {
      case MATHC_EXACT_RATIONAL:
        ok = fmpz_set_str(p, s->numerator, 10) == 0 && fmpz_set_str(q, s->denominator, 10) == 0 && !fmpz_is_zero(q);
        if (ok) {
          ca_set_fmpz(stack + top, p, ctx);
          ca_div_fmpz(stack + top, stack + top, q, ctx);
          ++top;
        }
        break;
      case MATHC_EXACT_PI: ca_pi(stack + top++, ctx); break;
      case MATHC_EXACT_I: ca_i(stack + top++, ctx); break;
      case MATHC_EXACT_ADD:
      case MATHC_EXACT_MUL:
        ok = s->count >= 1 && s->count <= top;
        for (size_t j = 1; ok && j < s->count; ++j) {
          ca_ptr acc = stack + top - s->count, x = stack + top - s->count + j;
          if (s->op == MATHC_EXACT_ADD) ca_add(acc, acc, x, ctx);
          else ca_mul(acc, acc, x, ctx);
        }
        if (ok) top -= s->count - 1;
        break;
      case MATHC_EXACT_POW:
        ok = top >= 2;
        if (ok) {
          fmpq_t e;
          fmpq_init(e);
          if (ca_get_fmpq(e, stack + top - 1, ctx)) ca_pow_fmpq(stack + top - 2, stack + top - 2, e, ctx);
          else ca_pow(stack + top - 2, stack + top - 2, stack + top - 1, ctx);
          fmpq_clear(e);
          --top;
        }
        break;
      default: {
        ok = top >= 1;
        if (!ok) break;
        ca_ptr x = stack + top - 1;
        switch (s->op) {
          case MATHC_EXACT_SIN: ca_sin(x, x, ctx); break;
          case MATHC_EXACT_COS: ca_cos(x, x, ctx); break;
          case MATHC_EXACT_TAN: ca_tan(x, x, ctx); break;
          case MATHC_EXACT_EXP: ca_exp(x, x, ctx); break;
          case MATHC_EXACT_LOG: ca_log(x, x, ctx); break;
          case MATHC_EXACT_ATAN: ca_atan(x, x, ctx); break;
          case MATHC_EXACT_ABS: ca_abs(x, x, ctx); break;
          case MATHC_EXACT_SINH:
          case MATHC_EXACT_COSH: { /* (e^x -+ e^-x)/2 */
            ca_t minus;
            ca_init(minus, ctx);
            ca_exp(x, x, ctx);
            ca_inv(minus, x, ctx);
            if (s->op == MATHC_EXACT_SINH) ca_sub(x, x, minus, ctx);
            else ca_add(x, x, minus, ctx);
            ca_div_si(x, x, 2, ctx);
            ca_clear(minus, ctx);
            break;
          }
          default: ok = 0;
        }
      }
    }
    if (ok && top > 0 && ca_is_special(stack + top - 1, ctx)) ok = 0; /* undefined (1/0), or Calcium gave up */
  }
  ok = ok && top == 1;
  if (ok) ca_set(out, stack, ctx);
  if (n) _ca_vec_clear(stack, (slong)n, ctx);
  fmpz_clear(p);
  fmpz_clear(q);
  return ok;
}

static void init_context(ca_ctx_t ctx, long precision_limit) {
  ca_ctx_init(ctx);
  ctx->options[CA_OPT_PREC_LIMIT] = precision_limit;
}

enum mathc_exact_answer mathc_exact_is_zero(const struct mathc_exact_step* steps, size_t n, long precision_limit) {
  ca_ctx_t ctx;
  ca_t x;
  enum mathc_exact_answer answer = MATHC_EXACT_UNKNOWN;
  init_context(ctx, precision_limit);
  ca_init(x, ctx);
  if (run(x, steps, n, ctx)) {
    truth_t const t = ca_check_is_zero(x, ctx);
    answer = t == T_TRUE ? MATHC_EXACT_YES : t == T_FALSE ? MATHC_EXACT_NO : MATHC_EXACT_UNKNOWN;
  }
  ca_clear(x, ctx);
  ca_ctx_clear(ctx);
  return answer;
}

enum mathc_exact_answer mathc_exact_sign(const struct mathc_exact_step* steps, size_t n, long precision_limit,
                                         int* sign) {
  ca_ctx_t ctx;
  ca_t x, zero;
  enum mathc_exact_answer answer = MATHC_EXACT_UNKNOWN;
  init_context(ctx, precision_limit);
  ca_init(x, ctx);
  ca_init(zero, ctx);
  if (run(x, steps, n, ctx)) {
    if (ca_check_is_zero(x, ctx) == T_TRUE) {
      *sign = 0;
      answer = MATHC_EXACT_YES;
    } else if (ca_check_is_real(x, ctx) == T_TRUE) {
      if (ca_check_gt(x, zero, ctx) == T_TRUE) {
        *sign = 1;
        answer = MATHC_EXACT_YES;
      } else if (ca_check_lt(x, zero, ctx) == T_TRUE) {
        *sign = -1;
        answer = MATHC_EXACT_YES;
      }
    }
  }
  ca_clear(x, ctx);
  ca_clear(zero, ctx);
  ca_ctx_clear(ctx);
  return answer;
}
