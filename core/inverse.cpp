// SPDX-License-Identifier: GPL-2.0-or-later
#include "core/inverse.hpp"

#include "core/det.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "core/hamilton.hpp"
#include "core/norm.hpp"

namespace mathc::num {
namespace {

double invertible_norm(const quat& u, const char* op) {
  double const n = sumsq(u);
  if (n == 0) throw domain_error(std::string(op) + ": " + format_quat(u) + " is not invertible (sumsq is 0)");
  return n;
}

}  // namespace

quat qinv(const quat& u) { return conj(u) / invertible_norm(u, "qinv"); }

cquat qinv(const cquat& a, quat_mode mode) {
  quat const ar = a.real(), ai = a.imag();
  if (mode == quat_mode::standard) {
    quat const d = det(a);
    if (sumsq(d) == 0)
      throw domain_error("qinv: " + format_quat(a) + " is not invertible in default mode (det is " +
                         format_quat(d) + ")");
    quat const inv_d = qinv(d);
    return make_cquat(hamilton(inv_d, conj(ai)), -hamilton(inv_d, conj(ar)));
  }
  if (sumsq(ar) == 0)
    throw domain_error("qinv: " + format_quat(a) + " is not invertible in dual mode (its real part is 0)");
  quat const inv_r = qinv(ar);
  return make_cquat(inv_r, -hamilton(hamilton(inv_r, ai), inv_r));
}

quat cinv(const quat& u) { return quat(u[0], u[1], u[2], -u[3]) / invertible_norm(u, "cinv"); }

}  // namespace mathc::num
