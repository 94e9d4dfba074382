// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/gather/shrink.hpp"

#include "core/lang/error.hpp"
#include "proofs/identity/sides.hpp"
#include "proofs/prove/variety.hpp"
#include "symbolic/quat.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <map>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace mathc::proofs {
namespace {

using complex = std::complex<double>;

/// A relative difference in doubles above which a point is worth its exact check: far below the trials'
/// tolerance, so that a near miss (an offset of 1e-12, a factor of 1.000001) is seen, and far above a few
/// roundings, so that a true point is rarely checked for nothing.
constexpr double visible_error = 1e-14;

/// The simplest points tried (in doubles, as one batch), and at most how many of them are checked exactly.
constexpr std::size_t simplest_count = 8192;
/// Tried in rounds of growing size, since most refutations are among the first few hundred.
constexpr std::size_t simplest_rounds[] = {256, 2048, simplest_count};
constexpr std::size_t exact_checks = 48;
/// Simple points moved onto a `given` condition, each by solving for one component per equation.
constexpr std::size_t projections = 48;
/// Exact checks while shrinking a known point.
constexpr std::size_t shrink_checks = 200;

/// One real part of an input's component: what the simplest points set and the shrinker moves.
struct slot {
  std::size_t input, component;
  bool imaginary;
};

/// The components of the inputs `id` uses, real parts then imaginary ones, in declaration order.
std::vector<slot> slots_of(const identity& id, const point& p) {
  std::vector<std::string> const used = used_inputs(id);
  std::vector<slot> out;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (std::find(used.begin(), used.end(), p[k].name) == used.end()) continue;
    for (std::size_t c = 0; c < p[k].components.size(); ++c) {
      out.push_back({k, c, false});
      if (p[k].complex) out.push_back({k, c, true});
    }
  }
  return out;
}

double get(const point& p, const slot& s) {
  complex const z = p[s.input].components[s.component];
  return s.imaginary ? z.imag() : z.real();
}

void set(point& p, const slot& s, double x) {
  complex& z = p[s.input].components[s.component];
  z = s.imaginary ? complex(z.real(), x) : complex(x, z.imag());
}

/// Every input of `id` at 0.
point zero_point(const identity& id) {
  point out;
  for (const auto& b : id.scope)
    if (b->from == binding::source::input)
      out.push_back({b->name, lang::is_complex(b->kind), std::vector<complex>(lang::components(b->kind)), {}});
  return out;
}

/// The exact value at `p` if it refutes there. A candidate whose exact value cannot be computed (a power of more
/// bits than the limit) is not one: the search goes on without it.
std::optional<refutation> refuting(const identity& id, const point& p) {
  try {
    exact_result e = exact_at(id, p);
    if (!e.refutes()) return std::nullopt;
    return refutation{p, std::move(e)};
  } catch (const error&) {
    return std::nullopt;
  }
}

/// Whether doubles show LHS and RHS apart at a point, so that it is worth the exact check.
bool visible(const point_check& c) { return c.outcome != check::undefined && c.error > visible_error; }

/// The first of `points` (smallest first) that refutes. Those where the doubles are undefined are not checked
/// exactly, and with `screened` neither are those they do not show apart.
std::optional<refutation> first_refuting(const identity& id, const std::vector<point>& points, bool screened) {
  std::vector<point_check> const checks = check_points(id, points);
  std::size_t checked = 0;
  for (std::size_t k = 0; k < points.size() && checked < exact_checks; ++k) {
    if (checks[k].outcome == check::undefined || (screened && !visible(checks[k]))) continue;
    ++checked;
    if (auto r = refuting(id, points[k])) return r;
  }
  return std::nullopt;
}

/// The values of `p` for the inputs' symbols (sym::symbolic_input's), as the rationals its doubles are.
GiNaC::exmap values_of(const identity& id, const point& p) {
  GiNaC::exmap out;
  std::vector<GiNaC::ex> const symbols = input_symbols(id);
  std::size_t s = 0;
  for (const auto& v : p)
    for (const complex& z : v.components) {
      out[symbols[s++]] = sym::from_numeric(z.real());
      if (v.complex) out[symbols[s++]] = sym::from_numeric(z.imag());
    }
  return out;
}

/// The smallest refutation on the condition `equations` near the simplest points: those of them on it, and
/// those moved onto it by solving for one component per equation, with the others kept.
std::optional<refutation> smallest_on_condition(const identity& id, const std::vector<GiNaC::ex>& equations,
                                                const std::vector<point>& simplest, bool screened) {
  std::optional<refutation> best;
  auto consider = [&](std::optional<refutation> r) {
    if (r && (!best || size_of(r->at) < size_of(best->at))) best = std::move(r);
  };
  // Integer points of the condition: it holds exactly at the point as it is. The first is the smallest of them.
  std::vector<bool> const holds = on_condition_in_doubles(id, simplest);
  std::vector<point> on;
  for (std::size_t k = 0; k < simplest.size(); ++k)
    if (holds[k]) on.push_back(simplest[k]);
  consider(first_refuting(id, on, screened));
  // Points solved onto it, whose one solved component may be a fraction or a root.
  std::vector<GiNaC::ex> const symbols = input_symbols(id);
  std::size_t budget = 300000;  // nodes given to normal() (proofs/prove/variety.hpp), as samples_on() spends
  std::size_t tried = 0;
  for (const point& p : simplest) {
    if (tried >= projections || budget == 0) break;
    if (best && size_of(best->at).irrational == 0 && size_of(best->at).fractional == 0 &&
        size_of(best->at).magnitude <= size_of(p).magnitude)
      break;  // an integer refutation no larger than every point still to be moved
    GiNaC::exmap const values = values_of(id, p);
    for (unsigned pick : {0u, 1u}) {
      ++tried;
      std::optional<GiNaC::exmap> const moved =
          point_on(equations, symbols, [&](const GiNaC::ex& s) { return values.at(s); }, pick, &budget);
      if (!moved) continue;
      try {
        exact_result e = exact_at(id, *moved);
        if (e.refutes()) consider(refutation{as_point(id, *moved), std::move(e)});
      } catch (const error&) {  // as in refuting()
      }
    }
  }
  return best;
}

/// Simpler values to try in place of `x`, simplest first: 0, then small integers (simpler than any fraction),
/// integers of smaller magnitude, simple fractions near a fraction, half, and the magnitude of a negative.
std::vector<double> simpler(double x) {
  std::vector<double> out;
  auto add = [&](double y) {
    if (y != x && std::find(out.begin(), out.end(), y) == out.end()) out.push_back(y);
  };
  if (x == 0) return out;
  bool const integer = std::trunc(x) == x;
  add(0);
  for (double k : {1.0, 2.0, 3.0}) {
    if (integer && k >= std::abs(x)) break;
    add(std::copysign(k, x));
    add(-std::copysign(k, x));
  }
  if (!integer) {
    add(std::round(x));
    add(std::trunc(x));
    // The convergents of x's continued fraction: 0.333333333 toward 1/3, 0.7071 toward 12/17.
    double h0 = 1, h1 = std::floor(x), k0 = 0, k1 = 1, rest = x - std::floor(x);
    for (int step = 0; step < 8 && rest > 1e-12 && k1 < 1e6; ++step) {
      double const a = std::floor(1 / rest);
      rest = 1 / rest - a;
      double const h = a * h1 + h0, k = a * k1 + k0;
      h0 = h1, h1 = h, k0 = k1, k1 = k;
      add(h / k);
    }
  } else {
    add(std::trunc(x / 2));
    add(x - std::copysign(1.0, x));
  }
  if (x < 0) add(-x);
  return out;
}

/// `known` made smaller by single and joint moves, each kept only where the point still refutes exactly; with
/// `screened`, a move the doubles do not show apart is not checked.
refutation shrink(const identity& id, refutation known, bool screened) {
  std::vector<slot> const slots = slots_of(id, known.at);
  std::size_t checks = 0;
  // Whether `candidate`, smaller than the point, refutes; if so it is the point.
  auto take = [&](const point& candidate) {
    if (checks >= shrink_checks || !(size_of(candidate) < size_of(known.at))) return false;
    if (screened && !visible(check_at(id, candidate))) return false;
    ++checks;
    std::optional<refutation> r = refuting(id, candidate);
    if (!r) return false;
    known = std::move(*r);
    return true;
  };
  for (bool changed = true; changed && checks < shrink_checks;) {
    changed = false;
    // Every non-zero component one step toward 0 at once, whole inputs at 0, then pairs of components: moves of
    // several at once, where one alone would not do (a bone's length and its target's distance, U*V == V*U
    // needing two of U's).
    {
      point candidate = known.at;
      for (const slot& s : slots)
        if (double const x = get(candidate, s); x != 0) set(candidate, s, std::abs(x) <= 1 ? 0 : x - std::copysign(1.0, x));
      changed = take(candidate) || changed;
    }
    for (std::size_t k = 0; k < known.at.size(); ++k) {
      point candidate = known.at;
      for (auto& z : candidate[k].components) z = 0;
      changed = take(candidate) || changed;
    }
    for (std::size_t a = 0; a < slots.size(); ++a)
      for (std::size_t b = a + 1; b < slots.size(); ++b) {
        if (get(known.at, slots[a]) == 0 || get(known.at, slots[b]) == 0) continue;
        point candidate = known.at;
        set(candidate, slots[a], 0);
        set(candidate, slots[b], 0);
        changed = take(candidate) || changed;
        double const x = get(known.at, slots[a]), y = get(known.at, slots[b]);
        if (std::abs(x) >= 2 && std::abs(y) >= 2) {  // both one step toward 0
          candidate = known.at;
          set(candidate, slots[a], x - std::copysign(1.0, x));
          set(candidate, slots[b], y - std::copysign(1.0, y));
          changed = take(candidate) || changed;
        }
      }
    for (const slot& s : slots)
      for (double y : simpler(get(known.at, s))) {
        point candidate = known.at;
        set(candidate, s, y);
        if (take(candidate)) {
          changed = true;
          break;
        }
      }
  }
  return known;
}

}  // namespace

point_size size_of(const point& p) {
  point_size out;
  auto real_part = [&](double x) {
    out.magnitude += std::abs(x);
    out.nonzero += x != 0;
    out.negative += x < 0;
    return std::trunc(x) == x;
  };
  for (const auto& v : p)
    for (std::size_t c = 0; c < v.components.size(); ++c) {
      // Both parts counted, so not `&&`.
      bool const real_integer = real_part(v.components[c].real());
      bool const imaginary_integer = real_part(v.components[c].imag());
      bool const integer = real_integer && imaginary_integer;
      if (v.exact.empty()) {
        out.fractional += !integer;
        continue;
      }
      // An exact text (`1/3`, `sqrt(2)/2`, `1+3i/4`): a letter other than i is a root or a constant.
      std::string const& text = v.exact[c];
      bool const root = std::any_of(text.begin(), text.end(),
                                    [](char ch) { return std::isalpha(static_cast<unsigned char>(ch)) && ch != 'i'; });
      if (root) ++out.irrational;
      else if (text.find('/') != std::string::npos) ++out.fractional;
    }
  return out;
}

std::vector<point> simplest_points(const identity& id, std::size_t count) {
  point const zero = zero_point(id);
  std::vector<slot> const slots = slots_of(id, zero);
  std::size_t const n = slots.size();
  std::vector<point> out{zero};
  // Magnitude s, then m non-zero components, then that many negative: each point's slots, parts and signs.
  for (int s = 1; s <= 3 * static_cast<int>(n) && out.size() < count; ++s)
    for (std::size_t m = 1; m <= std::min<std::size_t>(static_cast<std::size_t>(s), n) && out.size() < count; ++m) {
      // The parts: m magnitudes in 1..3 that sum to s.
      std::vector<std::vector<int>> parts;
      std::vector<int> part(m, 1);
      std::function<void(std::size_t, int)> compose = [&](std::size_t i, int left) {
        if (i + 1 == m) {
          if (left >= 1 && left <= 3) part[i] = left, parts.push_back(part);
          return;
        }
        for (int v = 1; v <= 3 && v < left; ++v) part[i] = v, compose(i + 1, left - v);
      };
      compose(0, s);
      if (parts.empty()) continue;
      for (std::size_t negative = 0; negative <= m && out.size() < count; ++negative) {
        std::vector<std::size_t> chosen(m);
        for (std::size_t i = 0; i < m; ++i) chosen[i] = i;
        for (bool more = true; more && out.size() < count;) {
          for (const auto& magnitudes : parts)
            for (unsigned signs = 0; signs < (1u << m) && out.size() < count; ++signs) {
              if (static_cast<std::size_t>(__builtin_popcount(signs)) != negative) continue;
              point p = zero;
              for (std::size_t i = 0; i < m; ++i)
                set(p, slots[chosen[i]], (signs >> i & 1u) ? -magnitudes[i] : magnitudes[i]);
              out.push_back(std::move(p));
            }
          // The next m of the n slots, in lexicographic order.
          std::size_t i = m;
          while (i > 0 && chosen[i - 1] == n - m + i - 1) --i;
          if (i == 0) more = false;
          else {
            ++chosen[i - 1];
            for (std::size_t j = i; j < m; ++j) chosen[j] = chosen[j - 1] + 1;
          }
        }
      }
    }
  return out;
}

std::optional<refutation> smallest_refutation(const identity& id, const std::vector<GiNaC::ex>& condition,
                                              const std::optional<refutation>& known) {
  // Doubles choose the points worth an exact check, unless they cannot see the known refutation at all (an
  // offset of 1e-20): then the simplest where they are defined are checked exactly.
  bool const screened = !known || visible(check_at(id, known->at));
  std::optional<refutation> best;
  if (id.given_lhs && !condition.empty()) {
    best = smallest_on_condition(id, condition, simplest_points(id, simplest_count), screened);
  } else {
    // Each round's new points after the last round's: the same points in the same order as all at once.
    std::size_t done = 0;
    for (std::size_t round : simplest_rounds) {
      std::vector<point> simplest = simplest_points(id, round);
      if (simplest.size() <= done) break;
      simplest.erase(simplest.begin(), simplest.begin() + static_cast<std::ptrdiff_t>(done));
      done += simplest.size();
      if ((best = first_refuting(id, simplest, screened))) break;
    }
    if (!best && known && known->at.size() == zero_point(id).size() &&
        std::all_of(known->at.begin(), known->at.end(), [](const input_value& v) { return v.exact.empty(); }))
      best = shrink(id, *known, screened);
  }
  if (known && (!best || size_of(known->at) < size_of(best->at))) return known;
  return best;
}

std::string replay_token(const identity& id, const point& p) {
  std::vector<std::string> const used = used_inputs(id);
  std::string out;
  auto number = [](double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", x);
    double const back = std::strtod(buffer, nullptr);
    for (int digits = 1; digits < 17; ++digits) {  // the shortest form that reads back exactly
      char shorter[32];
      std::snprintf(shorter, sizeof shorter, "%.*g", digits, x);
      if (std::strtod(shorter, nullptr) == back) return std::string(shorter);
    }
    return std::string(buffer);
  };
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (std::find(used.begin(), used.end(), p[k].name) == used.end()) continue;
    if (!out.empty()) out += ';';
    out += p[k].name + "=";
    for (std::size_t c = 0; c < p[k].components.size(); ++c) {
      if (c) out += ',';
      out += number(p[k].components[c].real());
      if (p[k].complex) out += "|" + number(p[k].components[c].imag());
    }
  }
  return out;
}

point parse_replay(const identity& id, const std::string& token) {
  std::map<std::string, std::string> given;
  std::stringstream in(token);
  for (std::string item; std::getline(in, item, ';');) {
    auto const eq = item.find('=');
    if (eq == std::string::npos) throw error("replay token: expected NAME=VALUES, got '" + item + "'");
    given[item.substr(0, eq)] = item.substr(eq + 1);
  }
  std::vector<std::string> const used = used_inputs(id);
  point p;
  for (const auto& b : id.scope) {
    if (b->from != binding::source::input) continue;
    input_value v{b->name, lang::is_complex(b->kind), {}, {}};
    auto const it = given.find(b->name);
    if (it == given.end()) {
      if (std::find(used.begin(), used.end(), b->name) != used.end())
        throw error("replay token: no value for input '" + b->name + "'");
      v.components.assign(lang::components(b->kind), 0.0);  // an input the identity does not use
      p.push_back(std::move(v));
      continue;
    }
    std::stringstream values(it->second);
    for (std::string c; std::getline(values, c, ',');) {
      char* end = nullptr;
      double const re = std::strtod(c.c_str(), &end);
      double im = 0;
      if (*end == '|') im = std::strtod(end + 1, &end);
      if (*end != '\0') throw error("replay token: '" + c + "' is not a number for input '" + b->name + "'");
      v.components.emplace_back(re, im);
    }
    if (v.components.size() != lang::components(b->kind))
      throw error("replay token: input '" + b->name + "' is a " + lang::to_string(b->kind) + " and needs " +
                  std::to_string(lang::components(b->kind)) + " components, got " +
                  std::to_string(v.components.size()));
    p.push_back(std::move(v));
    given.erase(it);
  }
  if (!given.empty()) throw error("replay token: '" + given.begin()->first + "' is not an input of this identity");
  return p;
}

}  // namespace mathc::proofs
