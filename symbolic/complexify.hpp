// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/complexify.hpp: the mode rule that extends a real bilinear product of quaternions to complex ones.
// Twin: core/complexify.hpp. Definition: docs/algebra.md, "Complex quaternions and QuaternionMode".
#pragma once

#include "core/lang/mode.hpp"
#include "symbolic/quat.hpp"

namespace mathc::sym {

/// C = A (x) B for a real bilinear product `p`, with A = Ar + i*Ai and B = Br + i*Bi:
///   standard mode  Cr = p(Ar,Br) - p(Ai,Bi),  Ci = p(Ai,Br) + p(Ar,Bi)    (i*i = -1)
///   dual mode      Cr = p(Ar,Br),             Ci = p(Ai,Br) + p(Ar,Bi)    (i*i = 0)
template <class RealProduct>
cquat complexify(RealProduct p, const cquat& a, const cquat& b, quat_mode mode) {
  quat re = p(a.re, b.re);
  if (mode == quat_mode::standard) re = subtract(re, p(a.im, b.im));
  return {re, add(p(a.im, b.re), p(a.re, b.im))};
}

}  // namespace mathc::sym
