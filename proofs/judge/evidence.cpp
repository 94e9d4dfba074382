// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/judge/evidence.cpp: the Schwartz-Zippel bound of exact random points.
#include "proofs/judge/evidence.hpp"

#include <algorithm>
#include <cmath>

namespace mathc::proofs {

std::optional<std::size_t> exact_points::bound_degree() const {
  if (!degree) return std::nullopt;
  return std::max<std::size_t>(*degree, 1);
}

std::optional<double> exact_points::error_probability() const {
  std::optional<std::size_t> const d = bound_degree();
  if (!d) return std::nullopt;
  double const p = std::pow(static_cast<double>(*d) / static_cast<double>(set_size()), static_cast<double>(points));
  return std::min(p, 1.0);
}

}  // namespace mathc::proofs
