// SPDX-License-Identifier: GPL-2.0-or-later
// core/approx.hpp: floating-point comparison scaled to the values compared, as Eigen's isApprox.
#pragma once

#include <Eigen/Core>

#include <algorithm>

namespace mathc::num {

/// |a - b| <= rel * max(|a|, |b|) + abs, elementwise norms as Eigen's isApprox; `abs` covers values that should
/// be 0, which a purely relative test never accepts (Eigen: isApprox(zero) is false unless exactly zero).
template <class A, class B>
bool is_approx(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b, double rel, double abs = 0) {
  return (a - b).norm() <= rel * std::max(a.norm(), b.norm()) + abs;
}

/// |x| <= abs.
template <class A>
bool is_negligible(const Eigen::MatrixBase<A>& x, double abs) {
  return x.norm() <= abs;
}

}  // namespace mathc::num
