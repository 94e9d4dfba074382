// SPDX-License-Identifier: GPL-2.0-or-later
#include "core/hamilton.hpp"

#include "core/complexify.hpp"

namespace mathc::num {

quat hamilton(const quat& u, const quat& v) {
  return quat(u[0] * v[0] - u[1] * v[1] - u[2] * v[2] - u[3] * v[3],
              u[0] * v[1] + u[1] * v[0] + u[2] * v[3] - u[3] * v[2],
              u[0] * v[2] - u[1] * v[3] + u[2] * v[0] + u[3] * v[1],
              u[0] * v[3] + u[1] * v[2] - u[2] * v[1] + u[3] * v[0]);
}

cquat hamilton(const cquat& a, const cquat& b, quat_mode mode) {
  return complexify([](const quat& u, const quat& v) { return hamilton(u, v); }, a, b, mode);
}

quat conj(const quat& u) { return quat(u[0], -u[1], -u[2], -u[3]); }

cquat conj(const cquat& a) { return cquat(a[0], -a[1], -a[2], -a[3]); }

cquat cconj(const cquat& a) { return a.conjugate(); }

}  // namespace mathc::num
