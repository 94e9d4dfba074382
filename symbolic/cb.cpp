// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/cb.cpp: the CB product by the transform that defines it (docs/algebra.md); core/cb.cpp is the
// written-out formula, so the two backends are two translations and the transform is checked between them.
// Twin: core/cb.cpp.
#include "symbolic/cb.hpp"

#include "symbolic/complexify.hpp"
#include "symbolic/hamilton.hpp"

namespace mathc::sym {

quat cb(const quat& u, const quat& v) {
  // The page's definition, U*V = (x0*V) ^ (U*x0), with its two sign flips x0*V = [v0 -v1 -v2 v3] and
  // U*x0 = [u0 u1 u2 -u3]. core/cb.cpp writes the product out; the differential test holds the two together.
  quat const x0_v{v[0], -v[1], -v[2], v[3]};
  quat const u_x0{u[0], u[1], u[2], -u[3]};
  return hamilton(x0_v, u_x0);
}

cquat cb(const cquat& a, const cquat& b, quat_mode mode) {
  return complexify([](const quat& u, const quat& v) { return cb(u, v); }, a, b, mode);
}

}  // namespace mathc::sym
