// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/certified.cpp: a GiNaC constant read twice, into Arb's real balls and into Calcium's exact numbers.
// Neither reading rounds: a ball encloses the value, a Calcium number is it. A node either reading does not know
// (a float, a function outside the list below) makes that reading fail, and the decision undecided.
#include "symbolic/certified.hpp"

#include "symbolic/exact_constant.h"

#include <arb.h>
#include <flint/fmpq.h>
#include <flint/fmpz.h>

#include <cmath>
#include <deque>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_set>
#include <vector>

namespace mathc::sym {
namespace {

using GiNaC::ex;

/// Each shared node once: an expression can be a small graph of a large tree (nested inverses share denominators).
bool has_symbol(const ex& e, std::unordered_set<const GiNaC::basic*>& seen) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) return true;
  if (e.nops() == 0 || !seen.insert(&GiNaC::ex_to<GiNaC::basic>(e)).second) return false;
  for (std::size_t k = 0; k < e.nops(); ++k)
    if (has_symbol(e.op(k), seen)) return true;
  return false;
}

bool has_symbol(const ex& e) {
  std::unordered_set<const GiNaC::basic*> seen;
  return has_symbol(e, seen);
}

const GiNaC::numeric* rational(const ex& e) {
  if (!GiNaC::is_a<GiNaC::numeric>(e)) return nullptr;
  const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(e);
  return n.is_rational() ? &n : nullptr;
}

// ---- FLINT's integers and rationals from CLN's

/// An fmpz from an integer of any size: through its decimal text past what a long holds.
class integer {
 public:
  explicit integer(const GiNaC::numeric& n) {
    fmpz_init(v_);
    if (n.is_pos_integer() || n.is_zero() || (-n).is_pos_integer()) {
      if (GiNaC::abs(n) < GiNaC::numeric(1L << 62)) {
        fmpz_set_si(v_, n.to_long());
        return;
      }
    }
    std::ostringstream text;
    text << n;
    fmpz_set_str(v_, text.str().c_str(), 10);
  }
  ~integer() { fmpz_clear(v_); }
  integer(const integer&) = delete;
  integer& operator=(const integer&) = delete;
  const fmpz* get() const { return v_; }

 private:
  fmpz_t v_;
};

class fraction {
 public:
  explicit fraction(const GiNaC::numeric& q) {
    fmpq_init(v_);
    integer const p(q.numer()), d(q.denom());
    fmpq_set_fmpz_frac(v_, p.get(), d.get());
  }
  ~fraction() { fmpq_clear(v_); }
  fraction(const fraction&) = delete;
  fraction& operator=(const fraction&) = delete;
  const fmpq* get() const { return v_; }

 private:
  fmpq_t v_;
};

GiNaC::numeric to_numeric(const fmpz_t z) {
  char* text = fmpz_get_str(nullptr, 10, z);
  GiNaC::numeric const n(text);
  flint_free(text);
  return n;
}

// ---- balls

class ball {
 public:
  ball() { arb_init(v_); }
  ~ball() { arb_clear(v_); }
  ball(const ball&) = delete;
  ball& operator=(const ball&) = delete;
  arb_ptr get() { return v_; }
  arb_srcptr get() const { return v_; }

 private:
  arb_t v_;
};

/// How a reading into balls ended: a ball, a ball too wide for an operation that needs a sign (more precision
/// may help), a value that is not real somewhere inside (Calcium may still read it), or a node balls cannot take.
enum class reading { ball, imprecise, not_real, unknown };

reading to_ball(arb_t out, const ex& e, slong prec);

reading function_to_ball(arb_t out, const ex& e, slong prec) {
  ball x;
  if (reading const r = to_ball(x.get(), e.op(0), prec); r != reading::ball) return r;
  if (is_ex_the_function(e, GiNaC::sin)) arb_sin(out, x.get(), prec);
  else if (is_ex_the_function(e, GiNaC::cos)) arb_cos(out, x.get(), prec);
  else if (is_ex_the_function(e, GiNaC::tan)) arb_tan(out, x.get(), prec);
  else if (is_ex_the_function(e, GiNaC::sinh)) arb_sinh(out, x.get(), prec);
  else if (is_ex_the_function(e, GiNaC::cosh)) arb_cosh(out, x.get(), prec);
  else if (is_ex_the_function(e, GiNaC::exp)) arb_exp(out, x.get(), prec);
  else if (is_ex_the_function(e, GiNaC::atan)) arb_atan(out, x.get(), prec);
  else if (is_ex_the_function(e, GiNaC::abs)) arb_abs(out, x.get());
  else if (is_ex_the_function(e, GiNaC::log)) {
    if (arb_is_negative(x.get()) || arb_is_zero(x.get())) return reading::not_real;
    if (!arb_is_positive(x.get())) return reading::imprecise;
    arb_log(out, x.get(), prec);
  } else {
    return reading::unknown;
  }
  return arb_is_finite(out) ? reading::ball : reading::imprecise;
}

reading power_to_ball(arb_t out, const ex& e, slong prec) {
  ball base;
  if (reading const r = to_ball(base.get(), e.op(0), prec); r != reading::ball) return r;
  if (const GiNaC::numeric* q = rational(e.op(1))) {
    if (q->is_integer()) {
      if (q->is_negative() && arb_contains_zero(base.get())) return reading::imprecise;
      integer const n(*q);
      arb_pow_fmpz(out, base.get(), n.get(), prec);
      return arb_is_finite(out) ? reading::ball : reading::imprecise;
    }
    if (arb_is_zero(base.get()) && q->is_positive()) {
      arb_zero(out);
      return reading::ball;
    }
    if (arb_is_negative(base.get())) return reading::not_real;  // GiNaC's (-8)^(1/3) is the principal, complex root
    if (!arb_is_positive(base.get())) return reading::imprecise;
    fraction const f(*q);
    arb_pow_fmpq(out, base.get(), f.get(), prec);
    return arb_is_finite(out) ? reading::ball : reading::imprecise;
  }
  ball exponent;
  if (reading const r = to_ball(exponent.get(), e.op(1), prec); r != reading::ball) return r;
  if (arb_is_negative(base.get())) return reading::not_real;
  if (!arb_is_positive(base.get())) return reading::imprecise;
  arb_pow(out, base.get(), exponent.get(), prec);
  return arb_is_finite(out) ? reading::ball : reading::imprecise;
}

reading to_ball(arb_t out, const ex& e, slong prec) {
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(e);
    if (!n.is_real()) return reading::not_real;
    if (!n.is_rational()) return reading::unknown;  // a float: no exact value to enclose
    fraction const f(n);
    arb_set_fmpq(out, f.get(), prec);
    return reading::ball;
  }
  if (GiNaC::is_a<GiNaC::constant>(e)) {
    if (e != GiNaC::Pi) return reading::unknown;
    arb_const_pi(out, prec);
    return reading::ball;
  }
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    bool const sum = GiNaC::is_a<GiNaC::add>(e);
    arb_set_si(out, sum ? 0 : 1);
    ball term;
    for (std::size_t k = 0; k < e.nops(); ++k) {
      if (reading const r = to_ball(term.get(), e.op(k), prec); r != reading::ball) return r;
      if (sum) arb_add(out, out, term.get(), prec);
      else arb_mul(out, out, term.get(), prec);
    }
    return reading::ball;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) return power_to_ball(out, e, prec);
  if (GiNaC::is_a<GiNaC::function>(e) && e.nops() == 1) return function_to_ball(out, e, prec);
  return reading::unknown;
}

/// The sign the ball of `x` shows at `prec` bits, if it shows one; `how` says how the reading ended.
std::optional<int> ball_sign(const ex& x, slong prec, reading& how) {
  ball b;
  how = to_ball(b.get(), x, prec);
  if (how != reading::ball) return std::nullopt;
  if (arb_is_positive(b.get())) return 1;
  if (arb_is_negative(b.get())) return -1;
  if (arb_is_zero(b.get())) return 0;  // an exact ball of 0: each step was exact (sin(0), 0*pi)
  how = reading::imprecise;
  return std::nullopt;
}

/// ball_sign at each precision from `from` to max_precision_bits, doubling, while more precision may help.
std::optional<int> ball_sign_rising(const ex& x, slong from, reading& how) {
  for (slong prec = from; prec <= max_precision_bits; prec *= 2) {
    if (std::optional<int> const s = ball_sign(x, prec, how)) return s;
    if (how != reading::imprecise) return std::nullopt;
  }
  return std::nullopt;
}

// ---- exact numbers

/// `x` as a program for Calcium (symbolic/exact_constant.h); the texts of its rationals live in `texts`.
class exact_program {
 public:
  /// False when `x` has a node Calcium is not given (a float, a symbol, a function outside the list).
  bool read(const ex& x) {
    if (GiNaC::is_a<GiNaC::numeric>(x)) {
      const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(x);
      if (!n.real().is_rational() || !n.imag().is_rational()) return false;
      push_rational(n.real());
      if (!n.imag().is_zero()) {
        push_rational(n.imag());
        steps_.push_back({MATHC_EXACT_I, 0, nullptr, nullptr});
        steps_.push_back({MATHC_EXACT_MUL, 2, nullptr, nullptr});
        steps_.push_back({MATHC_EXACT_ADD, 2, nullptr, nullptr});
      }
      return true;
    }
    if (GiNaC::is_a<GiNaC::constant>(x)) {
      if (x != GiNaC::Pi) return false;
      steps_.push_back({MATHC_EXACT_PI, 0, nullptr, nullptr});
      return true;
    }
    if (GiNaC::is_a<GiNaC::add>(x) || GiNaC::is_a<GiNaC::mul>(x) || GiNaC::is_a<GiNaC::power>(x)) {
      for (std::size_t k = 0; k < x.nops(); ++k)
        if (!read(x.op(k))) return false;
      mathc_exact_op const op = GiNaC::is_a<GiNaC::add>(x)   ? MATHC_EXACT_ADD
                                : GiNaC::is_a<GiNaC::mul>(x) ? MATHC_EXACT_MUL
                                                             : MATHC_EXACT_POW;
      steps_.push_back({op, x.nops(), nullptr, nullptr});
      return true;
    }
    if (!GiNaC::is_a<GiNaC::function>(x) || x.nops() != 1) return false;
    mathc_exact_op op;
    if (is_ex_the_function(x, GiNaC::sin)) op = MATHC_EXACT_SIN;
    else if (is_ex_the_function(x, GiNaC::cos)) op = MATHC_EXACT_COS;
    else if (is_ex_the_function(x, GiNaC::tan)) op = MATHC_EXACT_TAN;
    else if (is_ex_the_function(x, GiNaC::exp)) op = MATHC_EXACT_EXP;
    else if (is_ex_the_function(x, GiNaC::log)) op = MATHC_EXACT_LOG;
    else if (is_ex_the_function(x, GiNaC::atan)) op = MATHC_EXACT_ATAN;
    else if (is_ex_the_function(x, GiNaC::abs)) op = MATHC_EXACT_ABS;
    else if (is_ex_the_function(x, GiNaC::sinh)) op = MATHC_EXACT_SINH;
    else if (is_ex_the_function(x, GiNaC::cosh)) op = MATHC_EXACT_COSH;
    else return false;
    if (!read(x.op(0))) return false;
    steps_.push_back({op, 1, nullptr, nullptr});
    return true;
  }

  const mathc_exact_step* steps() const { return steps_.data(); }
  std::size_t size() const { return steps_.size(); }

 private:
  void push_rational(const GiNaC::numeric& q) {
    texts_.push_back(decimal(q.numer()));
    const char* p = texts_.back().c_str();
    texts_.push_back(decimal(q.denom()));
    steps_.push_back({MATHC_EXACT_RATIONAL, 0, p, texts_.back().c_str()});
  }

  static std::string decimal(const GiNaC::numeric& n) {
    std::ostringstream text;
    text << n;
    return text.str();
  }

  std::vector<mathc_exact_step> steps_;
  std::deque<std::string> texts_;  // a deque: the steps point into its strings, which must not move
};

/// Calcium's word on whether `x` is 0: nullopt when it cannot read `x` or cannot decide.
std::optional<bool> exact_is_zero(const ex& x) {
  exact_program program;
  if (!program.read(x)) return std::nullopt;
  switch (mathc_exact_is_zero(program.steps(), program.size(), max_precision_bits)) {
    case MATHC_EXACT_YES: return true;
    case MATHC_EXACT_NO: return false;
    default: return std::nullopt;
  }
}

/// Calcium's sign of a real `x`, for a constant balls cannot read (a complex step on the way: sqrt(-2)^2).
std::optional<int> exact_sign(const ex& x) {
  exact_program program;
  if (!program.read(x)) return std::nullopt;
  int sign = 0;
  if (mathc_exact_sign(program.steps(), program.size(), max_precision_bits, &sign) != MATHC_EXACT_YES)
    return std::nullopt;
  return sign;
}

/// The first precision tried: enough for most constants that are not 0 to show their sign at once.
slong const first_precision = 128;

/// The answers already found in this thread, by constant. The same constant comes back at every exact point of
/// a proof (an index, an exponent, a coefficient), and deciding it again cost as much each time: Calcium factors
/// the integers under a root (U((sqrt(1e300 + 1) - 1e150)*2e150): 85 ms, 89 times before its timeout). An
/// answer is a function of the constant alone, so a remembered one is the same answer. Emptied when full.
template <class Answer>
class remembered {
 public:
  template <class Decide>
  Answer operator()(const ex& x, Decide decide) {
    auto const found = answers_.find(x);
    if (found != answers_.end()) return found->second;
    Answer const answer = decide();
    if (answers_.size() >= capacity) answers_.clear();
    answers_.emplace(x, answer);
    return answer;
  }

 private:
  static constexpr std::size_t capacity = 4096;
  std::map<ex, Answer, GiNaC::ex_is_less> answers_;
};

}  // namespace

bool is_constant(const GiNaC::ex& x) { return !has_symbol(x); }

std::optional<int> sign_of(const GiNaC::ex& x) {
  if (const GiNaC::numeric* q = rational(x)) return q->is_zero() ? 0 : q->is_negative() ? -1 : 1;
  if (GiNaC::is_a<GiNaC::numeric>(x) || has_symbol(x)) return std::nullopt;
  thread_local remembered<std::optional<int>> signs;
  return signs(x, [&]() -> std::optional<int> {
    reading how;
    if (std::optional<int> const s = ball_sign(x, first_precision, how)) return s;
    if (how == reading::imprecise) {
      // A ball around 0 at 128 bits: most often the constant is 0, which only the exact reading shows.
      if (std::optional<bool> const zero = exact_is_zero(x)) {
        if (*zero) return 0;
      }
      return ball_sign_rising(x, 2 * first_precision, how);
    }
    if (how == reading::not_real) return exact_sign(x);
    return std::nullopt;
  });
}

std::optional<bool> is_zero_constant(const GiNaC::ex& x) {
  if (GiNaC::is_a<GiNaC::numeric>(x)) {
    const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(x);
    if (n.real().is_rational() && n.imag().is_rational()) return n.is_zero();
    return std::nullopt;
  }
  if (has_symbol(x)) return std::nullopt;
  thread_local remembered<std::optional<bool>> zeros;
  return zeros(x, [&]() -> std::optional<bool> {
    reading how;
    if (std::optional<int> const s = ball_sign(x, first_precision, how)) return *s == 0;
    if (std::optional<bool> const zero = exact_is_zero(x)) return zero;
    if (how == reading::imprecise) {
      if (std::optional<int> const s = ball_sign_rising(x, 2 * first_precision, how)) return *s == 0;
    }
    return std::nullopt;
  });
}

namespace {

void collect_symbols(const ex& e, GiNaC::lst& out) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    for (const ex& s : out)
      if (s.is_equal(e)) return;
    out.append(e);
  }
  for (std::size_t k = 0; k < e.nops(); ++k) collect_symbols(e.op(k), out);
}

}  // namespace

GiNaC::ex without_zero_coefficients(const GiNaC::ex& p) {
  ex const expanded = p.expand();
  if (!GiNaC::is_a<GiNaC::add>(expanded)) return expanded;
  // Only constants that are not numbers can hide a 0: a sum of plain rational terms is left alone.
  bool irrational = false;
  for (std::size_t k = 0; k < expanded.nops() && !irrational; ++k) {
    ex const term = expanded.op(k);
    for (std::size_t j = 0; j < (GiNaC::is_a<GiNaC::mul>(term) ? term.nops() : 1); ++j) {
      ex const factor = GiNaC::is_a<GiNaC::mul>(term) ? term.op(j) : term;
      if (!GiNaC::is_a<GiNaC::numeric>(factor) && !has_symbol(factor)) irrational = true;
    }
  }
  if (!irrational) return expanded;
  GiNaC::lst symbols;
  collect_symbols(expanded, symbols);
  ex collected = expanded;
  try {
    if (symbols.nops()) collected = GiNaC::collect(expanded, symbols, true);
  } catch (const std::runtime_error&) {
    return expanded;  // collect() takes polynomials: a root of a symbol (heronf(k, k, k)) leaves `p` as it is
  }
  ex out = 0;
  for (std::size_t k = 0; k < (GiNaC::is_a<GiNaC::add>(collected) ? collected.nops() : 1); ++k) {
    ex const term = GiNaC::is_a<GiNaC::add>(collected) ? collected.op(k) : collected;
    ex coefficient = 1, monomial = 1;
    for (std::size_t j = 0; j < (GiNaC::is_a<GiNaC::mul>(term) ? term.nops() : 1); ++j) {
      ex const factor = GiNaC::is_a<GiNaC::mul>(term) ? term.op(j) : term;
      (has_symbol(factor) ? monomial : coefficient) *= factor;
    }
    if (is_zero_constant(coefficient) != true) out += term;
  }
  return out.expand();
}

namespace {

/// decide_integer of a constant that is not a number: balls at rising precision, then Calcium.
integer_decision decide_integer_by_balls(const GiNaC::ex& x) {
  using kind = integer_decision::kind;
  for (slong prec = first_precision; prec <= max_precision_bits; prec *= 2) {
    ball b;
    reading const r = to_ball(b.get(), x, prec);
    if (r == reading::imprecise) continue;  // a sign inside x too close to call at this precision: try more
    if (r != reading::ball) break;
    arf_t low, high, ceiling;
    arf_init(low);
    arf_init(high);
    arf_init(ceiling);
    arb_get_lbound_arf(low, b.get(), prec);
    arb_get_ubound_arf(high, b.get(), prec);
    arf_ceil(ceiling, low);
    bool const no_integer = arf_cmp(ceiling, high) > 0;
    arf_clear(low);
    arf_clear(high);
    arf_clear(ceiling);
    if (no_integer) return {kind::not_integer, 0};
    fmpz_t n;
    fmpz_init(n);
    bool const unique = arb_get_unique_fmpz(n, b.get()) && mag_cmp_2exp_si(arb_radref(b.get()), -2) < 0;
    GiNaC::numeric const candidate = unique ? to_numeric(n) : GiNaC::numeric(0);
    fmpz_clear(n);
    if (!unique) continue;
    // One integer n in a narrow ball: x is n exactly, or x - n is a constant that is not 0.
    std::optional<bool> const zero = is_zero_constant(x - candidate);
    if (!zero) return {};
    return *zero ? integer_decision{kind::integer, candidate} : integer_decision{kind::not_integer, 0};
  }
  return {};
}

}  // namespace

integer_decision decide_integer(const GiNaC::ex& x) {
  using kind = integer_decision::kind;
  if (const GiNaC::numeric* q = rational(x)) return q->is_integer() ? integer_decision{kind::integer, *q}
                                                                     : integer_decision{kind::not_integer, 0};
  if (GiNaC::is_a<GiNaC::numeric>(x) || has_symbol(x)) return {};
  thread_local remembered<integer_decision> integers;
  return integers(x, [&] { return decide_integer_by_balls(x); });
}

namespace {

/// A ball of `x` with at least 60 bits of relative accuracy (or exact), found by 2048 bits of precision.
bool narrow_ball(const GiNaC::ex& x, ball& out) {
  if (has_symbol(x)) return false;
  for (slong prec = 64; prec <= 2048; prec *= 2) {
    reading const r = to_ball(out.get(), x, prec);
    if (r != reading::ball && r != reading::imprecise) return false;
    if (r == reading::ball && (arb_is_exact(out.get()) || arb_rel_accuracy_bits(out.get()) >= 60)) return true;
  }
  return false;
}

}  // namespace

std::optional<double> to_double(const GiNaC::ex& x) {
  ball b;
  if (!narrow_ball(x, b)) return std::nullopt;
  double const d = arf_get_d(arb_midref(b.get()), ARF_RND_NEAR);
  if (!(std::abs(d) <= 1e300)) return std::nullopt;
  return d;
}

std::string approximate(const GiNaC::ex& x) {
  ball b;
  if (!narrow_ball(x, b)) {
    std::ostringstream text;
    text << x;
    return text.str();
  }
  char* text = arb_get_str(b.get(), 6, ARB_STR_NO_RADIUS);
  std::string out = text;
  flint_free(text);
  return out;
}

}  // namespace mathc::sym
