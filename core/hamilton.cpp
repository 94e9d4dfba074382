// SPDX-License-Identifier: GPL-2.0-or-later
#include "core/hamilton.hpp"

#include "core/complexify.hpp"

namespace mathc::num {

quat hamilton(const quat& u, const quat& v) {
  auto const c = hamilton_components<double>(u, v);
  return quat(c[0], c[1], c[2], c[3]);
}

cquat hamilton(const cquat& a, const cquat& b, quat_mode mode) {
  return complexify([](const quat& u, const quat& v) { return hamilton(u, v); }, a, b, mode);
}

quat conj(const quat& u) {
  auto const c = conj_components<double>(u);
  return quat(c[0], c[1], c[2], c[3]);
}

cquat conj(const cquat& a) { return cquat(a[0], -a[1], -a[2], -a[3]); }

cquat cconj(const cquat& a) { return a.conjugate(); }

}  // namespace mathc::num
