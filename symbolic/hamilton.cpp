// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/hamilton.cpp: the Hamilton product from the multiplication table of 1, i, j, k.
// Twin: core/hamilton.cpp.
#include "symbolic/hamilton.hpp"

#include "symbolic/complexify.hpp"

namespace mathc::sym {

namespace {

/// e_a e_b = sign * e_unit for the units e_0..e_3 = 1, i, j, k: i^2 = j^2 = k^2 = -1, ij = k = -ji, jk = i = -kj,
/// ki = j = -ik. The product below is read off this table, not written out, so that it and core/hamilton.cpp's
/// written-out formula are two translations of the definition (the differential test holds them together).
struct unit_product {
  int sign;
  int unit;
};
constexpr unit_product units[4][4] = {
    //  1        i         j         k
    {{+1, 0}, {+1, 1}, {+1, 2}, {+1, 3}},  // 1
    {{+1, 1}, {-1, 0}, {+1, 3}, {-1, 2}},  // i
    {{+1, 2}, {-1, 3}, {-1, 0}, {+1, 1}},  // j
    {{+1, 3}, {+1, 2}, {-1, 1}, {-1, 0}},  // k
};

}  // namespace

quat hamilton(const quat& u, const quat& v) {
  quat out{0, 0, 0, 0};
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) out[units[a][b].unit] += units[a][b].sign * u[a] * v[b];
  return out;
}

cquat hamilton(const cquat& a, const cquat& b, quat_mode mode) {
  return complexify([](const quat& u, const quat& v) { return hamilton(u, v); }, a, b, mode);
}

quat conj(const quat& u) { return {u[0], -u[1], -u[2], -u[3]}; }

cquat conj(const cquat& a) { return {conj(a.re), conj(a.im)}; }

cquat cconj(const cquat& a) { return {a.re, scale(-1, a.im)}; }

}  // namespace mathc::sym
