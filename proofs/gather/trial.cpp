// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/gather/trial.cpp: drawing inputs, evaluating a batch of them in one walk, and meeting a `given` condition.
#include "proofs/gather/trial.hpp"

#include "core/lang/error.hpp"
#include "core/lang/diagnostic.hpp"
#include "core/numeric_backend.hpp"
#include "core/numeric_input.hpp"
#include "proofs/gather/random.hpp"
#include "proofs/identity/sides.hpp"
#include "symbolic/certified.hpp"
#include "symbolic/symbolic_backend.hpp"

#include <cln/exception.h>
#include <ginac/ginac.h>

#include <malloc.h>

#include <cmath>
#include <random>

namespace mathc::proofs {
namespace {

using num::numeric_backend;
using complex = std::complex<double>;

/// A batch's cost beyond its lanes' arithmetic (a column allocated for each node's result, the constants, the
/// checks) is paid once a batch: at 250 lanes it was a sixth of a trial of a short identity, at 500 a twelfth.
/// Every node's values of a batch are alive at once, 4 KB a column.
constexpr Eigen::Index batch_lanes = 500;

std::vector<const binding*> input_bindings(const identity& id) {
  std::vector<const binding*> out;
  for (const auto& b : id.scope)
    if (b->from == binding::source::input) out.push_back(b.get());
  return out;
}

/// Draws input components the way property-testing tools mix them.
class input_generator {
 public:
  explicit input_generator(std::uint64_t seed) : rng_(seed) {}

  /// The components of one value of `b`, into `out` (lang::components(b.kind) of them).
  void draw(const binding& b, complex* out) {
    std::size_t const n = lang::components(b.kind);
    double re[4] = {}, im[4] = {};
    draw_reals(re, n);
    if (lang::is_complex(b.kind)) draw_reals(im, n);
    if (b.kind == lang::input_kind::cquat) null_element(re, im);
    for (std::size_t k = 0; k < n; ++k) out[k] = complex(re[k], im[k]);
  }

  input_value draw(const binding& b) {
    input_value v{b.name, lang::is_complex(b.kind), std::vector<complex>(lang::components(b.kind)), {}};
    draw(b, v.components.data());
    return v;
  }

 private:
  double uniform() { return rng_.uniform(); }
  double normal() { return normal_(rng_); }  // one distribution throughout: it keeps the second normal it makes
  int small_integer() { return std::uniform_int_distribution<int>(-3, 3)(rng_); }
  std::size_t index(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }

  void draw_reals(double* x, std::size_t n) {
    double const shape = uniform();
    for (std::size_t k = 0; k < n; ++k) x[k] = shape < 0.25 ? small_integer() : normal();
    if (shape >= 0.45 && shape < 0.65 && n > 1) {
      x[index(n)] = 0;  // many claims change exactly when one component is 0
    } else if (shape >= 0.65 && shape < 0.75 && n > 1) {
      std::size_t const keep = index(n);
      for (std::size_t k = 0; k < n; ++k)
        if (k != keep) x[k] = 0;
    } else if (shape >= 0.75 && shape < 0.77) {
      for (std::size_t k = 0; k < n; ++k) x[k] = 0;
    } else if (shape >= 0.77) {
      static constexpr double powers_of_ten[] = {1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6};
      double const scale = powers_of_ten[std::uniform_int_distribution<int>(0, 12)(rng_)];
      for (std::size_t k = 0; k < n; ++k) x[k] *= scale;
    }
  }

  /// Now and then a complex quaternion without a default-mode inverse (Ai orthogonal to Ar, so det(A) = 0) or
  /// without a dual-mode one (Ar = 0).
  void null_element(double* re, double* im) {
    double const u = uniform();
    if (u < 0.05) {
      double rr = 0, ri = 0;
      for (std::size_t k = 0; k < 4; ++k) rr += re[k] * re[k], ri += re[k] * im[k];
      if (rr > 0)
        for (std::size_t k = 0; k < 4; ++k) im[k] -= ri / rr * re[k];
    } else if (u < 0.08) {
      for (std::size_t k = 0; k < 4; ++k) re[k] = 0;
    }
  }

  xoshiro256 rng_;
  normal_deviates normal_;
};

/// One component of one input: where a `given` condition's solution goes.
struct component_ref {
  std::size_t input, component;
  bool imaginary;
  GiNaC::ex symbol;
};

std::vector<component_ref> component_symbols(const identity& id) {
  std::vector<component_ref> out;
  std::size_t k = 0;
  for (const binding* b : input_bindings(id)) {
    sym::symbolic_backend::value const v = sym::symbolic_input(b->name, b->kind);
    for (std::size_t c = 0; c < v.size(); ++c) {
      if (GiNaC::is_a<GiNaC::symbol>(v.elements[c].re)) out.push_back({k, c, false, v.elements[c].re});
      if (GiNaC::is_a<GiNaC::symbol>(v.elements[c].im)) out.push_back({k, c, true, v.elements[c].im});
    }
    ++k;
  }
  return out;
}

/// Meets a condition's equations g1 = 0, g2 = 0, ... (the real and imaginary parts of each element of P - Q) by
/// solving them in turn, at each point, each for one component in which it is linear or quadratic and that no
/// earlier one was solved for, with the other components as drawn or as solved.
class condition_solver {
 public:
  explicit condition_solver(const identity& id) : symbols_(component_symbols(id)) {
    // What the symbolic arithmetic itself throws, and only that: a divisor that only normal() or eval() sees is
    // 0 (GiNaC's pole_error), a number past CLN's range. Running out of memory or an interruption goes on.
    try {
      solve_for_components(id);
    } catch (const GiNaC::pole_error&) {
      usable_ = false;
    } catch (const cln::runtime_exception&) {
      usable_ = false;
    }
  }

  bool usable() const { return usable_; }

  /// `e` at the point `values`, in doubles (a float pre-screen: exact_at decides); NaN where it is not a real
  /// number, and at a pole of `e` (cos(1/sumsq(U)) at U = 0), where GiNaC throws.
  static double value_at(const GiNaC::ex& e, const GiNaC::exmap& values) {
    try {
      GiNaC::ex const x = GiNaC::evalf(e.subs(values));
      return GiNaC::is_a<GiNaC::numeric>(x) ? GiNaC::ex_to<GiNaC::numeric>(x).to_double() : std::nan("");
    } catch (const GiNaC::pole_error&) {
      return std::nan("");
    } catch (const cln::runtime_exception&) {
      return std::nan("");
    }
  }

  /// Moves `p` onto the condition; false when no component gives a real solution there.
  bool satisfy(point& p) const {
    std::vector<bool> solved(symbols_.size(), false);
    for (const auto& ways : equations_) {
      bool done = false;
      // Where no component solves it (sumsq(U) = 1 at a point whose other components are larger than 1), the
      // components not solved yet are halved, toward the condition's points near 0, before the point is given up:
      // a condition keeps its trials instead of discarding half of them.
      for (int shrink = 0; !done && shrink < 8; ++shrink) {
        for (const auto& s : ways) {
          if (solved[s.symbol]) continue;  // it would undo an earlier equation
          if (solve(s, p)) {
            solved[s.symbol] = done = true;
            break;
          }
        }
        if (!done)
          for (std::size_t k = 0; k < symbols_.size(); ++k)
            if (!solved[k]) {
              const auto& r = symbols_[k];
              complex& z = p[r.input].components[r.component];
              z = r.imaginary ? complex(z.real(), z.imag() / 2) : complex(z.real() / 2, z.imag());
            }
      }
      if (!done) return false;
    }
    // A later solution may have moved a component an earlier equation depends on: each is checked at the end.
    if (equations_.size() > 1)
      for (const auto& g : polynomials_)
        if (!nearly_zero(g, p)) return false;
    return true;
  }

 private:
  /// Each equation of the condition, with the components it is linear or quadratic in.
  void solve_for_components(const identity& id) {
    sym::symbolic_backend backend;
    auto const s = *evaluate_condition(backend, id, [](const binding& b, std::size_t) {
      return sym::symbolic_input(b.name, b.kind);
    });
    for (std::size_t e = 0; e < s.first.size(); ++e)
      for (const GiNaC::ex& d : {s.first.elements[e].re - s.second.elements[e].re,
                                 s.first.elements[e].im - s.second.elements[e].im}) {
        // A coefficient certified 0 drops out (U(3)*(sqrt(3 + 2*sqrt(2)) - 1 - sqrt(2)) is 0, which normal() does
        // not see): an equation left 0 holds at every point, and is not solved for anything.
        GiNaC::ex const g = sym::without_zero_coefficients(GiNaC::numer(GiNaC::normal(d)).expand());
        if (g.is_zero()) continue;
        std::vector<solvable> ways;
        for (std::size_t k = symbols_.size(); k-- > 0;) {
          if (!g.is_polynomial(symbols_[k].symbol)) continue;  // degree() throws on a root of the symbol
          int const degree = g.degree(symbols_[k].symbol);
          if (degree < 1 || degree > 2) continue;
          ways.push_back({k, {g.coeff(symbols_[k].symbol, 0), g.coeff(symbols_[k].symbol, 1),
                              degree == 2 ? g.coeff(symbols_[k].symbol, 2) : GiNaC::ex(0)}});
        }
        if (ways.empty()) {
          usable_ = false;  // for no input component: no trial can be drawn on it
          return;
        }
        equations_.push_back(std::move(ways));
        polynomials_.push_back(g);
      }
  }


  struct solvable {
    std::size_t symbol;
    std::array<GiNaC::ex, 3> coefficients;  ///< of x^0, x^1, x^2
  };

  /// Sets the component of `s` so that its equation holds at `p`, the other components as they are there.
  bool solve(const solvable& s, point& p) const {
    GiNaC::exmap values;
    for (std::size_t k = 0; k < symbols_.size(); ++k) {
      if (k == s.symbol) continue;
      const auto& r = symbols_[k];
      complex const z = p[r.input].components[r.component];
      values[r.symbol] = GiNaC::numeric(r.imaginary ? z.imag() : z.real());
    }
    auto value_of = [&](const GiNaC::ex& e) { return value_at(e, values); };
    double const c0 = value_of(s.coefficients[0]), c1 = value_of(s.coefficients[1]), c2 = value_of(s.coefficients[2]);
    double x;
    if (c2 != 0) {
      double const disc = c1 * c1 - 4 * c2 * c0;
      if (!(disc >= 0)) return false;
      // Each root in turn, so that both branches of the condition are tried (a^2 = 2: a = sqrt(2) and -sqrt(2)).
      double const root = (flip_ = !flip_) ? std::sqrt(disc) : -std::sqrt(disc);
      x = (-c1 + root) / (2 * c2);
    } else if (c1 != 0) {
      x = -c0 / c1;
    } else {
      return false;
    }
    if (!std::isfinite(x)) return false;
    const auto& r = symbols_[s.symbol];
    complex& z = p[r.input].components[r.component];
    z = r.imaginary ? complex(z.real(), x) : complex(x, z.imag());
    return true;
  }

  /// Whether g is 0 at `p` up to rounding: below 1e-9 of the sum of its terms' magnitudes there.
  bool nearly_zero(const GiNaC::ex& g, const point& p) const {
    GiNaC::exmap values;
    for (const auto& r : symbols_) {
      complex const z = p[r.input].components[r.component];
      values[r.symbol] = GiNaC::numeric(r.imaginary ? z.imag() : z.real());
    }
    double value = 0, scale = 0;
    for (std::size_t k = 0; k < (GiNaC::is_a<GiNaC::add>(g) ? g.nops() : 1); ++k) {
      double const t = value_at(GiNaC::is_a<GiNaC::add>(g) ? g.op(k) : g, values);
      if (std::isnan(t)) return false;
      value += t;
      scale += std::abs(t);
    }
    return std::abs(value) <= 1e-9 * (1 + scale);
  }

  std::vector<component_ref> symbols_;
  std::vector<std::vector<solvable>> equations_;
  std::vector<GiNaC::ex> polynomials_;  ///< the equations themselves, g = 0
  bool usable_ = true;
  mutable bool flip_ = false;  ///< which root of a quadratic the next solution takes
};

/// `|a - b|^2` over every element, every lane at once; with `norms`, `|a|^2` and `|b|^2` too, in the same pass.
Eigen::ArrayXd squared_differences(const numeric_backend::value& a, const numeric_backend::value& b,
                                   std::pair<Eigen::ArrayXd, Eigen::ArrayXd>* norms = nullptr) {
  Eigen::Index const n = a.elements.empty() ? 0 : a.elements[0].size();
  Eigen::ArrayXd d = Eigen::ArrayXd::Zero(n);
  if (norms) *norms = {Eigen::ArrayXd::Zero(n), Eigen::ArrayXd::Zero(n)};
  auto add = [&](const Eigen::ArrayXd& x, const Eigen::ArrayXd& y) {
    d += (x - y).square();
    if (norms) norms->first += x.square(), norms->second += y.square();
  };
  for (std::size_t k = 0; k < a.size(); ++k) {
    const num::lane_column &x = a.elements[k], &y = b.elements[k];
    add(x.re(), y.re());
    if (!x.is_real() && !y.is_real()) {
      add(x.im(), y.im());
    } else if (x.is_real() != y.is_real()) {  // (0 - y)^2 is y^2, to the bit
      const Eigen::ArrayXd& im = x.is_real() ? y.im() : x.im();
      d += im.square();
      if (norms) (x.is_real() ? norms->second : norms->first) += im.square();
    }
  }
  return d;
}

/// A batch of inputs: for each input binding, its components (rows) at each trial (columns).
using lanes = std::vector<Eigen::MatrixXcd>;

lanes lanes_of(const std::vector<const binding*>& inputs, const std::vector<point>& points) {
  lanes out;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    Eigen::MatrixXcd m(lang::components(inputs[k]->kind), points.size());
    for (std::size_t t = 0; t < points.size(); ++t)
      for (Eigen::Index c = 0; c < m.rows(); ++c) m(c, t) = points[t][k].components[c];
    out.push_back(std::move(m));
  }
  return out;
}

point point_at(const std::vector<const binding*>& inputs, const lanes& batch, Eigen::Index t) {
  point p;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const Eigen::MatrixXcd& m = batch[k];
    p.push_back({inputs[k]->name, lang::is_complex(inputs[k]->kind), {m.col(t).data(), m.col(t).data() + m.rows()}, {}});
  }
  return p;
}

/// The sides at every trial of `batch` (columns `first` to `first + count - 1`), in one walk; a domain error in
/// one lane is thrown for the batch.
sides<numeric_backend> evaluate_batch(numeric_backend& backend, const identity& id, const lanes& batch,
                                      Eigen::Index first, Eigen::Index count) {
  return evaluate_sides(backend, id, [&](const binding& b, std::size_t k) {
    return num::numeric_input(backend, b.kind, batch[k].middleCols(first, count));
  });
}

/// Each lane of `s` held to `tolerance`: the relative error |lhs - rhs| / max(|lhs|, |rhs|), the norms of every
/// lane computed at once.
std::vector<point_check> classify(const sides<numeric_backend>& s, double tolerance) {
  std::pair<Eigen::ArrayXd, Eigen::ArrayXd> norms;
  Eigen::ArrayXd d = squared_differences(s.lhs, s.rhs, &norms);
  d = d.sqrt();  // in place: no column more than the three the sums are in
  Eigen::ArrayXd &a = norms.first, &b = norms.second;
  a = a.sqrt();
  b = b.sqrt();
  Eigen::ArrayXd const error = (a.max(b) > 0).select(d / a.max(b), 0.0);
  std::vector<point_check> out(static_cast<std::size_t>(d.size()));
  for (Eigen::Index t = 0; t < d.size(); ++t) {
    point_check& c = out[static_cast<std::size_t>(t)];
    if (!std::isfinite(a(t)) || !std::isfinite(b(t))) {
      c.reason = "a side is not finite (overflow)";
      continue;
    }
    c.outcome = error(t) > tolerance ? check::fails : check::holds;
    c.error = error(t);
    c.difference = d(t);
  }
  return out;
}

/// Each trial of `batch` checked, the batch at once, a trial where the identity is undefined marked as such
/// (numeric_backend::mark_undefined). A batch with another error is split into single trials, each evaluated as
/// it would be alone: what it throws is the identity's error, or its trial's domain error.
/// Each lane of `backend` is one trial; the backend is kept from batch to batch for the constants it keeps.
std::vector<point_check> check_batch(numeric_backend& backend, const identity& id, const lanes& batch) {
  Eigen::Index const count = backend.lanes();
  double const tolerance = id.given_lhs ? given_tolerance : trial_tolerance;
  try {
    backend.mark_undefined(true);
    std::vector<point_check> out = classify(evaluate_batch(backend, id, batch, 0, count), tolerance);
    for (Eigen::Index t = 0; t < count; ++t)
      if (const std::string* why = backend.undefined(t))
        out[static_cast<std::size_t>(t)] = {check::undefined, 0, *why, 0};
    return out;
  } catch (const error&) {
  }
  std::vector<point_check> out;
  for (Eigen::Index t = 0; t < count; ++t) {
    try {
      numeric_backend single(1);
      out.push_back(classify(evaluate_batch(single, id, batch, t, 1), tolerance)[0]);
    } catch (const error& e) {
      if (e.kind() != error_kind::domain) throw;
      out.push_back({check::undefined, 0, e.what(), 0});
    }
  }
  return out;
}

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

}  // namespace

std::uint64_t identity_seed(std::uint64_t run_seed, const identity& id) {
  return fnv1a(qualified_name(id)) ^ (run_seed * 0x9E3779B97F4A7C15ull);
}

point_check check_at(const identity& id, const point& p) { return check_points(id, {p})[0]; }

std::vector<point_check> check_points(const identity& id, const std::vector<point>& points) {
  // In batches of the trials' size: a batch's values, every node's, are alive at once.
  std::vector<const binding*> const inputs = input_bindings(id);
  std::vector<point_check> out;
  for (std::size_t first = 0; first < points.size(); first += batch_lanes) {
    std::size_t const n = std::min<std::size_t>(batch_lanes, points.size() - first);
    auto const from = points.begin() + static_cast<std::ptrdiff_t>(first);
    numeric_backend backend(static_cast<Eigen::Index>(n));
    std::vector<point_check> const c =
        check_batch(backend, id, lanes_of(inputs, {from, from + static_cast<std::ptrdiff_t>(n)}));
    out.insert(out.end(), c.begin(), c.end());
  }
  return out;
}

std::vector<bool> on_condition_in_doubles(const identity& id, const std::vector<point>& points) {
  std::vector<const binding*> const inputs = input_bindings(id);
  lanes const batch = lanes_of(inputs, points);
  auto at = [&](Eigen::Index first, Eigen::Index count) {
    numeric_backend backend(count);
    backend.mark_undefined(true);
    auto const s = *evaluate_condition(backend, id, [&](const binding& b, std::size_t k) {
      return num::numeric_input(backend, b.kind, batch[k].middleCols(first, count));
    });
    Eigen::ArrayXd const d = squared_differences(s.first, s.second);
    std::vector<bool> out;
    for (Eigen::Index t = 0; t < count; ++t) out.push_back(!backend.undefined(t) && d(t) == 0);
    return out;
  };
  auto const n = static_cast<Eigen::Index>(points.size());
  if (!id.given_lhs || n == 0) return std::vector<bool>(points.size(), !id.given_lhs);
  // In batches of the trials' size, as check_points; a domain error the backend does not mark splits its batch.
  std::vector<bool> out;
  for (Eigen::Index first = 0; first < n; first += batch_lanes) {
    Eigen::Index const count = std::min<Eigen::Index>(batch_lanes, n - first);
    try {
      std::vector<bool> const part = at(first, count);
      out.insert(out.end(), part.begin(), part.end());
      continue;
    } catch (const error& e) {
      if (e.kind() != error_kind::domain) throw;
    }
    for (Eigen::Index t = first; t < first + count; ++t) {
      try {
        out.push_back(at(t, 1)[0]);
      } catch (const error& e) {
        if (e.kind() != error_kind::domain) throw;
        out.push_back(false);
      }
    }
  }
  return out;
}

trial_outcome run_trials(const identity& id, std::size_t count, std::uint64_t seed) {
  // A batch's values are allocated and freed as a whole, each batch: glibc would hand the memory back to the
  // kernel after every one (brk, and a TLB flush) and fault it in again for the next. Kept instead.
  static bool const kept = [] { return ::mallopt(M_TRIM_THRESHOLD, 256 << 20) && ::mallopt(M_TOP_PAD, 16 << 20); }();
  (void)kept;
  trial_outcome out;
  input_generator gen(seed);
  std::optional<condition_solver> condition;
  if (id.given_lhs) {
    condition.emplace(id);
    if (!condition->usable()) {
      out.record.condition_unsolvable = true;
      return out;
    }
  }
  std::vector<const binding*> const inputs = input_bindings(id);
  std::size_t unsatisfiable = 0;
  lanes batch(inputs.size());  // reused from batch to batch
  std::optional<numeric_backend> backend;  // as well, while the batches have the same number of lanes
  for (std::size_t done = 0; done < count;) {
    std::size_t const n = std::min<std::size_t>(batch_lanes, count - done);
    Eigen::Index drawn = 0;
    if (condition) {
      // A condition is met point by point, each solved for one of its components.
      std::vector<point> points;
      for (std::size_t t = 0; t < n; ++t) {
        point p;
        for (const binding* b : inputs) p.push_back(gen.draw(*b));
        if (condition->satisfy(p)) points.push_back(std::move(p));
        else ++unsatisfiable;
      }
      batch = lanes_of(inputs, points);
      drawn = static_cast<Eigen::Index>(points.size());
    } else {
      drawn = static_cast<Eigen::Index>(n);
      for (std::size_t k = 0; k < inputs.size(); ++k) batch[k].resize(lang::components(inputs[k]->kind), drawn);
      for (Eigen::Index t = 0; t < drawn; ++t)
        for (std::size_t k = 0; k < inputs.size(); ++k) gen.draw(*inputs[k], batch[k].col(t).data());
    }
    done += n;
    if (drawn == 0) continue;
    if (!backend || backend->lanes() != drawn) backend.emplace(drawn);
    std::vector<point_check> const checks = check_batch(*backend, id, batch);
    for (Eigen::Index t = 0; t < drawn; ++t) {
      const point_check& c = checks[static_cast<std::size_t>(t)];
      if (c.outcome == check::undefined) {
        ++out.record.skipped;
        if (out.record.skip_reason.empty()) out.record.skip_reason = c.reason;
        continue;
      }
      ++out.record.run;
      if (c.outcome == check::holds) out.record.max_error = std::max(out.record.max_error, c.error);
      else if (out.failures.size() < 8) out.failures.push_back(point_at(inputs, batch, t));
    }
  }
  out.record.unsatisfiable = unsatisfiable;
  return out;
}

}  // namespace mathc::proofs
