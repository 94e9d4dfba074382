// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/polynomial.hpp"

#include <flint/fmpz.h>
#include <flint/fmpz_mpoly.h>
#include <flint/fmpz_mpoly_factor.h>

#include <cstdlib>
#include <map>
#include <new>
#include <sstream>

namespace mathc::proofs {
namespace {

using GiNaC::ex;
using GiNaC::numeric;

// FLINT aborts the process when memory runs out; as std::bad_alloc it is the worker's memory limit, as it is for
// GiNaC and CLN. Installed before FLINT's first allocation.
void* throwing_malloc(std::size_t size) {
  if (void* p = std::malloc(size)) return p;
  throw std::bad_alloc();
}
void* throwing_calloc(std::size_t count, std::size_t size) {
  if (void* p = std::calloc(count, size)) return p;
  throw std::bad_alloc();
}
void* throwing_realloc(void* old, std::size_t size) {
  if (void* p = std::realloc(old, size)) return p;
  throw std::bad_alloc();
}
void use_throwing_allocator() {
  static bool const installed = [] {
    __flint_set_memory_functions(throwing_malloc, throwing_calloc, throwing_realloc, std::free);
    return true;
  }();
  (void)installed;
}

/// The polynomial ring Z[x1..xn] over the symbols of the polynomials at hand, and the translation both ways.
class ring {
 public:
  explicit ring(const std::vector<ex>& polynomials) {
    use_throwing_allocator();
    for (const ex& p : polynomials)
      for (GiNaC::const_preorder_iterator it = p.preorder_begin(); it != p.preorder_end(); ++it)
        if (GiNaC::is_a<GiNaC::symbol>(*it) && index_.emplace(*it, symbols_.size()).second) symbols_.push_back(*it);
    fmpz_mpoly_ctx_init(ctx_, static_cast<slong>(std::max<std::size_t>(symbols_.size(), 1)), ORD_LEX);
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
      std::vector<ulong> exponents(symbols_.size() + 1, 0);
      auto read_factor = [&](const ex& f) {
        if (GiNaC::is_a<numeric>(f)) {
          if (!GiNaC::ex_to<numeric>(f).is_rational()) return false;
          c *= GiNaC::ex_to<numeric>(f);
          return true;
        }
        if (GiNaC::is_a<GiNaC::symbol>(f)) {
          exponents[index_.at(f)] += 1;
          return true;
        }
        if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::symbol>(f.op(0)) && GiNaC::is_a<numeric>(f.op(1)) &&
            GiNaC::ex_to<numeric>(f.op(1)).is_pos_integer()) {
          exponents[index_.at(f.op(0))] += static_cast<ulong>(GiNaC::ex_to<numeric>(f.op(1)).to_long());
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
    std::vector<ulong> exponents(symbols_.size() + 1, 0);
    fmpz_t c;
    fmpz_init(c);
    for (slong k = 0; k < fmpz_mpoly_length(p.get(), ctx_); ++k) {
      fmpz_mpoly_get_term_coeff_fmpz(c, p.get(), k, ctx_);
      fmpz_mpoly_get_term_exp_ui(exponents.data(), p.get(), k, ctx_);
      GiNaC::exvector factors{number(c)};
      for (std::size_t j = 0; j < symbols_.size(); ++j)
        if (exponents[j] != 0) factors.push_back(GiNaC::pow(symbols_[j], static_cast<long>(exponents[j])));
      terms.push_back(GiNaC::dynallocate<GiNaC::mul>(std::move(factors)));
    }
    fmpz_clear(c);
    return GiNaC::dynallocate<GiNaC::add>(std::move(terms));
  }

  const fmpz_mpoly_ctx_struct* context() const { return ctx_; }

 private:
  static void set(fmpz_t out, const numeric& n) {
    if (n.is_integer() && GiNaC::abs(n) < numeric(1L << 62)) {
      fmpz_set_si(out, n.to_long());
      return;
    }
    std::ostringstream digits;
    digits << n;
    fmpz_set_str(out, digits.str().c_str(), 10);
  }
  static numeric number(const fmpz_t c) {
    if (fmpz_fits_si(c)) return numeric(fmpz_get_si(c));
    char* digits = fmpz_get_str(nullptr, 10, c);
    numeric const n(digits);
    flint_free(digits);
    return n;
  }

  std::vector<ex> symbols_;
  std::map<ex, std::size_t, GiNaC::ex_is_less> index_;
  mutable fmpz_mpoly_ctx_t ctx_;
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

}  // namespace mathc::proofs
