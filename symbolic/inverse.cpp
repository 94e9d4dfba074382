// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/inverse.cpp: the inverses as quotients by sumsq, left unexpanded (GiNaC rational functions).
// Twin: core/inverse.cpp.
#include "symbolic/inverse.hpp"

#include "core/lang/error.hpp"
#include "symbolic/det.hpp"
#include "symbolic/format.hpp"
#include "symbolic/hamilton.hpp"
#include "symbolic/norm.hpp"
#include "symbolic/residual.hpp"

namespace mathc::sym {

namespace {

/// sumsq(u), or a domain error naming `op` when it normal()s to 0.
GiNaC::ex invertible_sumsq(const char* op, const quat& u) {
  GiNaC::ex const s = sumsq(u);
  if (sym::is_zero(s))
    throw error(std::string(op) + ": " + format_quat(u) + " is not invertible (sumsq is 0)", error_kind::domain);
  return s;
}

}  // namespace

quat qinv(const quat& u) { return scale(1 / invertible_sumsq("qinv", u), conj(u)); }

cquat qinv(const cquat& a, quat_mode mode) {
  if (mode == quat_mode::standard) {
    quat const d = det(a);
    if (sym::is_zero(sumsq(d)))
      throw error("qinv: " + format_quat(a) + " is not invertible in default mode (det is " + format_quat(d) + ")",
                  error_kind::domain);
    // qinv(det(A)) is real, so its product with Ai° - i*Ar° is the same in either mode: re qinv(det)^Ai°,
    // im -qinv(det)^Ar°.
    quat const inv_det = qinv(d);
    return {hamilton(inv_det, conj(a.im)), scale(-1, hamilton(inv_det, conj(a.re)))};
  }
  if (sym::is_zero(sumsq(a.re)))
    throw error("qinv: " + format_quat(a) + " is not invertible in dual mode (its real part is 0)", error_kind::domain);
  quat const inv_re = qinv(a.re);
  // `^` associates to the left: (qinv(Ar) ^ Ai) ^ qinv(Ar).
  return {inv_re, scale(-1, hamilton(hamilton(inv_re, a.im), inv_re))};
}

quat cinv(const quat& u) { return scale(1 / invertible_sumsq("cinv", u), quat{u[0], u[1], u[2], -u[3]}); }

}  // namespace mathc::sym
