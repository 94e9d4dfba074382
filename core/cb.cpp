// SPDX-License-Identifier: GPL-2.0-or-later
#include "core/cb.hpp"

#include "core/complexify.hpp"

namespace mathc::num {

quat cb(const quat& u, const quat& v) {
  return quat(u[0] * v[0] + u[1] * v[1] + u[2] * v[2] + u[3] * v[3],
              u[1] * v[0] - u[0] * v[1] + u[3] * v[2] - u[2] * v[3],
              u[2] * v[0] - u[0] * v[2] + u[1] * v[3] - u[3] * v[1],
              u[0] * v[3] - u[3] * v[0] - u[2] * v[1] + u[1] * v[2]);
}

cquat cb(const cquat& a, const cquat& b, quat_mode mode) {
  return complexify([](const quat& u, const quat& v) { return cb(u, v); }, a, b, mode);
}

}  // namespace mathc::num
