// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/prove/polynomial.hpp"

#include <gmp.h>

#include <flint/fmpq.h>
#include <flint/fmpq_mpoly.h>
#include <flint/fmpz.h>
#include <flint/fmpz_mpoly.h>
#include <flint/fmpz_mpoly_factor.h>

#include <cstdint>
#include <cstdlib>
#include <map>
#include <memory>
#include <new>
#include <sstream>

namespace mathc::proofs {
namespace {

using GiNaC::ex;
using GiNaC::numeric;

// FLINT and GMP abort the process when memory runs out. Their allocators are replaced by ones that call the
// handler instead, installed before FLINT's first allocation.
void (*allocation_failure)() = nullptr;
[[noreturn]] void failed_allocation() {
  if (allocation_failure) allocation_failure();
  throw std::bad_alloc();  // the best that can be done outside a worker: FLINT's frames may not unwind cleanly
}
void* checked(void* p) {
  if (!p) failed_allocation();
  return p;
}
void* flint_allocate(std::size_t size) { return checked(std::malloc(size)); }
void* flint_allocate_zeros(std::size_t count, std::size_t size) { return checked(std::calloc(count, size)); }
void* flint_reallocate(void* old, std::size_t size) { return checked(std::realloc(old, size)); }
void* gmp_allocate(std::size_t size) { return checked(std::malloc(size)); }
void* gmp_reallocate(void* old, std::size_t, std::size_t size) { return checked(std::realloc(old, size)); }
void gmp_free(void* p, std::size_t) { std::free(p); }
void use_checked_allocator() {
  static bool const installed = [] {
    __flint_set_memory_functions(flint_allocate, flint_allocate_zeros, flint_reallocate, std::free);
    mp_set_memory_functions(gmp_allocate, gmp_reallocate, gmp_free);
    return true;
  }();
  (void)installed;
}

/// An integer of GiNaC's as FLINT's, and back.
void set(fmpz_t out, const numeric& n) {
  if (n.is_integer() && GiNaC::abs(n) < numeric(1L << 62)) {
    fmpz_set_si(out, n.to_long());
    return;
  }
  std::ostringstream digits;
  digits << n;
  fmpz_set_str(out, digits.str().c_str(), 10);
}
numeric number(const fmpz_t c) {
  if (fmpz_fits_si(c)) return numeric(fmpz_get_si(c));
  char* digits = fmpz_get_str(nullptr, 10, c);
  numeric const n(digits);
  flint_free(digits);
  return n;
}

/// Whether `e` is taken whole as an unknown of the ring: a symbol, or what is neither a number, a sum, a product
/// nor a power with a positive integer exponent (a function, a root, 1/x). An expression that is 0 as a
/// polynomial in such unknowns is 0 whatever their values, so the zero test stays sound; it may miss a 0 that
/// rests on a relation between them (sqrt(x)^2 = x), which the caller's other methods are for.
bool is_unknown(const ex& e) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) return true;
  if (GiNaC::is_a<numeric>(e) || GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) return false;
  return !(GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<numeric>(e.op(1)) &&
           GiNaC::ex_to<numeric>(e.op(1)).is_pos_integer());
}

/// The unknowns of `polynomials` (is_unknown), in the order first met, each with its index.
struct symbol_index {
  explicit symbol_index(const std::vector<ex>& polynomials) {
    // Each node once: a tree walk of an unexpanded product is exponential in its depth. The nodes are held, as
    // op() may make one anew, whose address a freed one could otherwise share.
    std::map<const GiNaC::basic*, ex> seen;
    std::vector<ex> stack(polynomials.rbegin(), polynomials.rend());
    while (!stack.empty()) {
      ex const e = stack.back();
      stack.pop_back();
      if (!seen.emplace(&GiNaC::ex_to<GiNaC::basic>(e), e).second) continue;
      if (is_unknown(e)) {
        if (index.emplace(e, symbols.size()).second) symbols.push_back(e);
        continue;
      }
      for (std::size_t k = e.nops(); k-- > 0;) stack.push_back(e.op(k));
    }
  }
  std::vector<ex> symbols;
  std::map<ex, std::size_t, GiNaC::ex_is_less> index;
};

/// The polynomial ring Z[x1..xn] over the symbols of the polynomials at hand, and the translation both ways.
class ring {
 public:
  explicit ring(const std::vector<ex>& polynomials) : symbols_(polynomials) {
    use_checked_allocator();
    fmpz_mpoly_ctx_init(ctx_, static_cast<slong>(std::max<std::size_t>(symbols_.symbols.size(), 1)), ORD_LEX);
  }
  ~ring() { fmpz_mpoly_ctx_clear(ctx_); }
  ring(const ring&) = delete;
  ring& operator=(const ring&) = delete;

  /// A polynomial of the ring, cleared on destruction.
  class poly {
   public:
    explicit poly(const ring& r) : ring_(r) { fmpz_mpoly_init(p_, r.ctx_); }
    ~poly() { fmpz_mpoly_clear(p_, ring_.ctx_); }
    poly(const poly&) = delete;
    poly& operator=(const poly&) = delete;
    fmpz_mpoly_struct* get() { return p_; }
    const fmpz_mpoly_struct* get() const { return p_; }

   private:
    const ring& ring_;
    fmpz_mpoly_t p_;
  };

  /// `e` (expanded here) times the lcm of its coefficients' denominators; false when it is not a polynomial in
  /// the symbols with rational coefficients.
  bool read(const ex& e, poly& out) const {
    ex const x = e.expand();
    std::vector<std::pair<numeric, std::vector<ulong>>> terms;
    auto read_term = [&](const ex& t) {
      numeric c = 1;
      std::vector<ulong> exponents(symbols_.symbols.size() + 1, 0);
      auto read_factor = [&](const ex& f) {
        if (GiNaC::is_a<numeric>(f)) {
          if (!GiNaC::ex_to<numeric>(f).is_rational()) return false;
          c *= GiNaC::ex_to<numeric>(f);
          return true;
        }
        // A symbol the unexpanded form did not show (x^(y+1) expands to x*x^y) is not a polynomial's.
        auto const symbol = GiNaC::is_a<GiNaC::power>(f) ? f.op(0) : f;
        auto const at = symbols_.index.find(symbol);
        if (!GiNaC::is_a<GiNaC::symbol>(symbol) || at == symbols_.index.end()) return false;
        if (GiNaC::is_a<GiNaC::symbol>(f)) {
          exponents[at->second] += 1;
          return true;
        }
        if (GiNaC::is_a<numeric>(f.op(1)) && GiNaC::ex_to<numeric>(f.op(1)).is_pos_integer()) {
          exponents[at->second] += static_cast<ulong>(GiNaC::ex_to<numeric>(f.op(1)).to_long());
          return true;
        }
        return false;
      };
      if (GiNaC::is_a<GiNaC::mul>(t)) {
        for (std::size_t k = 0; k < t.nops(); ++k)
          if (!read_factor(t.op(k))) return false;
      } else if (!read_factor(t)) {
        return false;
      }
      terms.emplace_back(c, std::move(exponents));
      return true;
    };
    if (GiNaC::is_a<GiNaC::add>(x)) {
      for (std::size_t k = 0; k < x.nops(); ++k)
        if (!read_term(x.op(k))) return false;
    } else if (!x.is_zero() && !read_term(x)) {
      return false;
    }
    numeric scale = 1;
    for (const auto& t : terms) scale = GiNaC::lcm(scale, t.first.denom());
    fmpz_t c;
    fmpz_init(c);
    for (auto& [coefficient, exponents] : terms) {
      set(c, coefficient * scale);
      fmpz_mpoly_push_term_fmpz_ui(out.get(), c, exponents.data(), ctx_);
    }
    fmpz_clear(c);
    fmpz_mpoly_sort_terms(out.get(), ctx_);
    fmpz_mpoly_combine_like_terms(out.get(), ctx_);
    return true;
  }

  ex write(const poly& p) const {
    GiNaC::exvector terms;
    std::vector<ulong> exponents(symbols_.symbols.size() + 1, 0);
    fmpz_t c;
    fmpz_init(c);
    for (slong k = 0; k < fmpz_mpoly_length(p.get(), ctx_); ++k) {
      fmpz_mpoly_get_term_coeff_fmpz(c, p.get(), k, ctx_);
      fmpz_mpoly_get_term_exp_ui(exponents.data(), p.get(), k, ctx_);
      GiNaC::exvector factors{number(c)};
      for (std::size_t j = 0; j < symbols_.symbols.size(); ++j)
        if (exponents[j] != 0) factors.push_back(GiNaC::pow(symbols_.symbols[j], static_cast<long>(exponents[j])));
      terms.push_back(GiNaC::dynallocate<GiNaC::mul>(std::move(factors)));
    }
    fmpz_clear(c);
    return GiNaC::dynallocate<GiNaC::add>(std::move(terms));
  }

  const fmpz_mpoly_ctx_struct* context() const { return ctx_; }

 private:
  symbol_index symbols_;
  mutable fmpz_mpoly_ctx_t ctx_;
};

/// Expands a GiNaC tree in Q[x1..xn], each node of the tree once, within a budget of terms.
class expander {
 public:
  struct too_large {};
  struct not_polynomial {};

  expander(const ex& e, std::size_t max_terms) : symbols_({e}), max_terms_(max_terms) {
    use_checked_allocator();
    fmpq_mpoly_ctx_init(ctx_, static_cast<slong>(std::max<std::size_t>(symbols_.symbols.size(), 1)), ORD_LEX);
  }
  ~expander() {
    known_.clear();  // before the context they were made in
    fmpq_mpoly_ctx_clear(ctx_);
  }
  expander(const expander&) = delete;
  expander& operator=(const expander&) = delete;

  /// A polynomial of the context, cleared on destruction.
  class poly {
   public:
    explicit poly(const expander& x) : x_(x) { fmpq_mpoly_init(p_, x.ctx_); }
    ~poly() { fmpq_mpoly_clear(p_, x_.ctx_); }
    poly(const poly&) = delete;
    poly& operator=(const poly&) = delete;
    fmpq_mpoly_struct* get() { return p_; }

   private:
    const expander& x_;
    fmpq_mpoly_t p_;
  };

  /// `e` expanded; throws too_large or not_polynomial.
  poly& expand(const ex& e) {
    if (auto const it = known_.find(&GiNaC::ex_to<GiNaC::basic>(e)); it != known_.end()) return *it->second.value;
    auto out = std::make_unique<poly>(*this);
    if (GiNaC::is_a<numeric>(e)) {
      numeric const n = GiNaC::ex_to<numeric>(e);
      if (!n.is_rational()) throw not_polynomial{};
      fmpq_t q;
      fmpq_init(q);
      set(fmpq_numref(q), n.numer());
      set(fmpq_denref(q), n.denom());
      fmpq_mpoly_set_fmpq(out->get(), q, ctx_);
      fmpq_clear(q);
    } else if (is_unknown(e)) {
      auto const at = symbols_.index.find(e);
      if (at == symbols_.index.end()) throw not_polynomial{};  // not met walking the tree: never, but not a crash
      fmpq_mpoly_gen(out->get(), static_cast<slong>(at->second), ctx_);
    } else if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
      bool const sum = GiNaC::is_a<GiNaC::add>(e);
      fmpq_mpoly_set_si(out->get(), sum ? 0 : 1, ctx_);
      // The operands come in an order that changes from one process to the next, and so do the partial sums
      // and products: the budget is for the node's whole value, which does not; a partial one is only stopped
      // far past it, where it would run away.
      for (std::size_t k = 0; k < e.nops(); ++k) {
        poly& operand = expand(e.op(k));
        if (sum) fmpq_mpoly_add(out->get(), out->get(), operand.get(), ctx_);
        else fmpq_mpoly_mul(out->get(), out->get(), operand.get(), ctx_);
        check(*out, runaway_);
      }
      check(*out, max_terms_);
    } else if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<numeric>(e.op(1)) &&
               GiNaC::ex_to<numeric>(e.op(1)).is_pos_integer()) {
      poly& base = expand(e.op(0));
      numeric const k = GiNaC::ex_to<numeric>(e.op(1));
      ulong const power = static_cast<ulong>(k.to_long());
      // t terms to the k have at most C(t+k-1, k) (the monomials of degree k in t unknowns): FLINT's power when
      // that is within the budget, else one product at a time, each checked, so as to stop where it passes it.
      double const t = static_cast<double>(fmpq_mpoly_length(base.get(), ctx_));
      double bound = 1;
      for (ulong j = 1; j <= power && bound <= static_cast<double>(max_terms_); ++j) bound = bound * (t - 1 + j) / j;
      if (bound <= static_cast<double>(max_terms_)) {
        if (!fmpq_mpoly_pow_ui(out->get(), base.get(), power, ctx_)) throw too_large{};
      } else {
        fmpq_mpoly_set(out->get(), base.get(), ctx_);
        for (ulong j = 1; j < power; ++j) {
          fmpq_mpoly_mul(out->get(), out->get(), base.get(), ctx_);
          check(*out, max_terms_);
        }
      }
      check(*out, max_terms_);
    } else {
      throw not_polynomial{};
    }
    return *known_.emplace(&GiNaC::ex_to<GiNaC::basic>(e), entry{e, std::move(out)}).first->second.value;
  }

  ex write(poly& p) const {
    GiNaC::exvector terms;
    std::vector<ulong> exponents(symbols_.symbols.size() + 1, 0);
    fmpq_t c;
    fmpq_init(c);
    for (slong k = 0; k < fmpq_mpoly_length(p.get(), ctx_); ++k) {
      fmpq_mpoly_get_term_coeff_fmpq(c, p.get(), k, ctx_);
      fmpq_mpoly_get_term_exp_ui(exponents.data(), p.get(), k, ctx_);
      GiNaC::exvector factors{number(fmpq_numref(c)) / number(fmpq_denref(c))};
      for (std::size_t j = 0; j < symbols_.symbols.size(); ++j)
        if (exponents[j] != 0) factors.push_back(GiNaC::pow(symbols_.symbols[j], static_cast<long>(exponents[j])));
      terms.push_back(GiNaC::dynallocate<GiNaC::mul>(std::move(factors)));
    }
    fmpq_clear(c);
    return GiNaC::dynallocate<GiNaC::add>(std::move(terms));
  }

 private:
  void check(poly& p, std::size_t limit) const {
    if (static_cast<std::size_t>(fmpq_mpoly_length(p.get(), ctx_)) > limit) throw too_large{};
  }

  symbol_index symbols_;
  std::size_t max_terms_;
  std::size_t runaway_ = max_terms_ > SIZE_MAX / 64 ? SIZE_MAX : 64 * max_terms_;
  mutable fmpq_mpoly_ctx_t ctx_;
  // By node: GiNaC shares a subexpression used twice, and a tree walk would expand it as often as it is used.
  // Each entry holds its node, as op() may make a node anew (a product's power): freed, its address could be
  // another node's.
  struct entry {
    ex node;
    std::unique_ptr<poly> value;
  };
  std::map<const GiNaC::basic*, entry> known_;
};

}  // namespace

std::optional<ex> polynomial_gcd(const ex& a, const ex& b) {
  ring const r({a, b});
  ring::poly pa(r), pb(r), g(r);
  if (!r.read(a, pa) || !r.read(b, pb)) return std::nullopt;
  if (!fmpz_mpoly_gcd(g.get(), pa.get(), pb.get(), r.context())) return std::nullopt;
  return r.write(g);
}

std::optional<std::vector<std::pair<ex, int>>> polynomial_factors(const ex& g) {
  ring const r({g});
  ring::poly p(r);
  if (!r.read(g, p)) return std::nullopt;
  std::vector<std::pair<ex, int>> out;
  if (fmpz_mpoly_is_fmpz(p.get(), r.context())) return out;
  fmpz_mpoly_factor_t f;
  fmpz_mpoly_factor_init(f, r.context());
  bool const factored = fmpz_mpoly_factor(f, p.get(), r.context());
  for (slong k = 0; factored && k < f->num; ++k) {
    ring::poly base(r);
    fmpz_mpoly_set(base.get(), f->poly + k, r.context());
    out.emplace_back(r.write(base), static_cast<int>(fmpz_get_si(f->exp + k)));
  }
  fmpz_mpoly_factor_clear(f, r.context());
  if (!factored) return std::nullopt;
  return out;
}

polynomial_expansion expand_polynomial(const ex& e, std::size_t max_terms) {
  polynomial_expansion out;
  try {
    expander x(e, max_terms);
    out.value = x.write(x.expand(e));
    out.outcome = polynomial_expansion::status::expanded;
  } catch (const expander::too_large&) {
    out.outcome = polynomial_expansion::status::too_large;
  } catch (const expander::not_polynomial&) {
    out.outcome = polynomial_expansion::status::not_polynomial;
  }
  return out;
}

void on_allocation_failure(void (*handler)()) {
  allocation_failure = handler;
  use_checked_allocator();  // now, as Arb and Calcium (symbolic/certified.hpp) allocate through FLINT too
}

}  // namespace mathc::proofs
