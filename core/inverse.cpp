// SPDX-License-Identifier: GPL-2.0-or-later
#include "core/inverse.hpp"

#include "core/det.hpp"
#include "core/lang/error.hpp"
#include "core/format.hpp"
#include "core/hamilton.hpp"
#include "core/norm.hpp"

namespace mathc::num {
namespace {

/// The scale of `u` (norm.hpp), which is 0 only for 0: a real quaternion is invertible unless it is 0.
double invertible_scale(const quat& u, const char* op) {
  double const s = binary_scale(u);
  if (s == 0)
    throw error(std::string(op) + ": " + format_quat(u) + " is not invertible (sumsq is 0)", error_kind::domain);
  return s;
}

/// The inverse of `a` scaled to elements in [0.5, 1] (both inverses are homogeneous of degree -1).
cquat scaled_qinv(const cquat& a, const cquat& shown, quat_mode mode);

}  // namespace

// conj(u)/sumsq(u) = (conj(v)/sumsq(v))/s with v = u/s: the same value, computed without overflow or underflow.
quat qinv(const quat& u) {
  double const s = invertible_scale(u, "qinv");
  quat const v = u / s;
  return conj(v) / sumsq(v) / s;
}

cquat qinv(const cquat& a, quat_mode mode) {
  double const s = binary_scale(a);
  return scaled_qinv(s == 0 ? a : cquat(a / s), a, mode) / s;
}

quat cinv(const quat& u) {
  double const s = invertible_scale(u, "cinv");
  quat const v = u / s;
  return quat(v[0], v[1], v[2], -v[3]) / sumsq(v) / s;
}

namespace {

cquat scaled_qinv(const cquat& b, const cquat& a, quat_mode mode) {
  quat const ar = b.real(), ai = b.imag();
  if (mode == quat_mode::standard) {
    quat const d = det(b);
    if (sumsq(d) == 0)
      throw error("qinv: " + format_quat(a) + " is not invertible in default mode (det is " + format_quat(det(a)) + ")",
                  error_kind::domain);
    quat const inv_d = qinv(d);
    return make_cquat(hamilton(inv_d, conj(ai)), -hamilton(inv_d, conj(ar)));
  }
  if (sumsq(ar) == 0)
    throw error("qinv: " + format_quat(a) + " is not invertible in dual mode (its real part is 0)", error_kind::domain);
  quat const inv_r = qinv(ar);
  return make_cquat(inv_r, -hamilton(hamilton(inv_r, ai), inv_r));
}

}  // namespace

}  // namespace mathc::num
