// SPDX-License-Identifier: GPL-2.0-or-later
#include "core/cb.hpp"

#include "core/complexify.hpp"

namespace mathc::num {

quat cb(const quat& u, const quat& v) {
  auto const c = cb_components<double>(u, v);
  return quat(c[0], c[1], c[2], c[3]);
}

cquat cb(const cquat& a, const cquat& b, quat_mode mode) {
  return complexify([](const quat& u, const quat& v) { return cb(u, v); }, a, b, mode);
}

}  // namespace mathc::num
