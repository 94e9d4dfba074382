// SPDX-License-Identifier: GPL-2.0-or-later
#include "core/norm.hpp"

#include "core/lang/error.hpp"
#include "core/format.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mathc::num {

double sumsq(const quat& u) { return u.squaredNorm(); }
double sumsq(const cquat& a) { return a.squaredNorm(); }

double dot(const quat& u, const quat& v) { return u.dot(v); }
complex dot(const cquat& a, const cquat& b) { return a.dot(b); }  // Eigen's dot conjugates its left side, too

namespace {

double binary_scale_of(double largest) {
  if (largest == 0 || !std::isfinite(largest)) return largest;
  return std::ldexp(1.0, std::ilogb(largest) + 1);
}

}  // namespace

double binary_scale(const quat& u) { return binary_scale_of(u.cwiseAbs().maxCoeff()); }
double binary_scale(const cquat& a) {
  double largest = 0;
  for (Eigen::Index k = 0; k < a.size(); ++k) largest = std::max({largest, std::abs(a[k].real()), std::abs(a[k].imag())});
  return binary_scale_of(largest);
}

namespace {

[[noreturn]] void throw_zero(const std::string& value) {
  throw error("unitV: " + value + " has magnitude 0, so it has no direction", error_kind::domain);
}

}  // namespace

double unit_v(double x) {
  if (x == 0) throw_zero(format_number(x));
  return x > 0 ? 1.0 : -1.0;
}

complex unit_v(complex z) {
  if (z == 0.0) throw_zero(format_number(z));
  return z / std::abs(z);
}

quat unit_v(const quat& u) {
  double const s = binary_scale(u);
  if (s == 0) throw_zero(format_quat(u));
  quat const v = u / s;
  return v / v.norm();
}

cquat unit_v(const cquat& a) {
  double const s = binary_scale(a);
  if (s == 0) throw_zero(format_quat(a));
  cquat const b = a / s;
  return b / b.norm();
}

double heronf(double a, double b, double c) {
  double const p = (a + b + c) / 2;
  double const radicand = p * (p - a) * (p - b) * (p - c);
  if (std::isnan(radicand))
    throw error(
        "heronf: sides " + format_number(a) + ", " + format_number(b) + ", " + format_number(c) + " are not numbers",
        error_kind::domain);
  if (radicand >= 0) return std::sqrt(radicand);
  // A degenerate triangle (a + b = c) can round to a radicand just below zero: its area is 0.
  double const scale = p * p * p * p;
  if (radicand >= -64 * std::numeric_limits<double>::epsilon() * scale) return 0;
  throw error(
      "heronf: sides " + format_number(a) + ", " + format_number(b) + ", " + format_number(c) + " form no triangle",
      error_kind::domain);
}

}  // namespace mathc::num
