// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/conform/shrink.cpp: greedy shrinking, component by component, until no move is taken.
#include "proofs/conform/shrink.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

namespace mathc::proofs::conform {
namespace {

int significant_digits(double x) {
  char buffer[32];
  auto const end = std::to_chars(buffer, buffer + sizeof buffer, std::abs(x), std::chars_format::scientific).ptr;
  std::string const s(buffer, end);
  std::size_t const e = s.find('e');
  std::string mantissa = s.substr(0, e);
  int digits = 0;
  for (char ch : mantissa) digits += ch >= '0' && ch <= '9';
  return digits;
}

/// The values to try for one component, simplest first.
std::vector<double> candidates(double x) {
  std::vector<double> out = {0};
  double const sign = std::signbit(x) ? -1 : 1;
  for (int v = 1; v <= 3; ++v) out.insert(out.end(), {sign * v, -sign * v});
  double const magnitude = std::abs(x);
  if (std::isfinite(magnitude) && magnitude > 0) {
    // 1, 2 and 5 times powers of ten, from 10^-k up to the component's magnitude: a bug that needs a large
    // component keeps the smallest large one that shows it.
    int const top = static_cast<int>(std::floor(std::log10(magnitude)));
    for (int p = std::min(top, 0) - 1; p <= top; ++p)
      for (double m : {1.0, 2.0, 5.0}) {
        double const v = m * std::pow(10.0, p);
        if (v <= magnitude) out.push_back(sign * v);
      }
    for (int digits = 1; digits <= 3; ++digits) {
      char buffer[32];
      auto const end = std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::scientific, digits - 1).ptr;
      out.push_back(std::strtod(std::string(buffer, end).c_str(), nullptr));
    }
    out.push_back(std::round(x));
  }
  return out;
}

}  // namespace

double complexity(double x) {
  if (x == 0) return 0;
  double const magnitude = std::abs(x);
  return 1 + significant_digits(x) + std::abs(std::log10(magnitude)) / 1000 + (std::signbit(x) ? 1e-6 : 0);
}

call shrink(const call& failing, const std::function<bool(const call&)>& still_fails, std::size_t max_steps) {
  call best = failing;
  int const n = info(failing.id).arguments * info(failing.id).width;
  std::size_t steps = 0;
  for (bool moved = true; moved && steps < max_steps;) {
    moved = false;
    for (int k = 0; k < n && steps < max_steps; ++k)
      for (double v : candidates(best.x[k])) {
        if (!(complexity(v) < complexity(best.x[k]))) continue;
        call trial = best;
        trial.x[k] = v;
        ++steps;
        if (still_fails(trial)) {
          best = trial;
          moved = true;
          break;
        }
        if (steps >= max_steps) break;
      }
  }
  return best;
}

}  // namespace mathc::proofs::conform
