// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/hamilton.cpp: the Hamilton product from the multiplication table of 1, i, j, k.
// Twin: core/hamilton.cpp.
#include "symbolic/hamilton.hpp"

#include "symbolic/complexify.hpp"

namespace mathc::sym {

quat hamilton(const quat& u, const quat& v) {
  // (u0 + u1 i + u2 j + u3 k)(v0 + v1 i + v2 j + v3 k) with ij = k, jk = i, ki = j and ji = -k, kj = -i, ik = -j.
  return {u[0] * v[0] - u[1] * v[1] - u[2] * v[2] - u[3] * v[3],
          u[0] * v[1] + u[1] * v[0] + u[2] * v[3] - u[3] * v[2],
          u[0] * v[2] - u[1] * v[3] + u[2] * v[0] + u[3] * v[1],
          u[0] * v[3] + u[1] * v[2] - u[2] * v[1] + u[3] * v[0]};
}

cquat hamilton(const cquat& a, const cquat& b, quat_mode mode) {
  return complexify([](const quat& u, const quat& v) { return hamilton(u, v); }, a, b, mode);
}

quat conj(const quat& u) { return {u[0], -u[1], -u[2], -u[3]}; }

cquat conj(const cquat& a) { return {conj(a.re), conj(a.im)}; }

cquat cconj(const cquat& a) { return {a.re, scale(-1, a.im)}; }

}  // namespace mathc::sym
