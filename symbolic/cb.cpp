// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/cb.cpp: the CB product as the four formulas of docs/algebra.md, deliberately not via the transform,
// so that the transform identity tests one against the other.
// Twin: core/cb.cpp.
#include "symbolic/cb.hpp"

#include "symbolic/complexify.hpp"

namespace mathc::sym {

quat cb(const quat& u, const quat& v) {
  return {u[0] * v[0] + u[1] * v[1] + u[2] * v[2] + u[3] * v[3],
          u[1] * v[0] - u[0] * v[1] + u[3] * v[2] - u[2] * v[3],
          u[2] * v[0] - u[0] * v[2] + u[1] * v[3] - u[3] * v[1],
          u[0] * v[3] - u[3] * v[0] - u[2] * v[1] + u[1] * v[2]};
}

cquat cb(const cquat& a, const cquat& b, quat_mode mode) {
  return complexify([](const quat& u, const quat& v) { return cb(u, v); }, a, b, mode);
}

}  // namespace mathc::sym
