// SPDX-License-Identifier: GPL-2.0-or-later
// core/complexify.hpp: the mode rule that extends a real bilinear product of quaternions to complex ones.
// Twin: symbolic/complexify.hpp. Definition: docs/algebra.md, "Complex quaternions and QuaternionMode".
#pragma once

#include "core/lang/mode.hpp"
#include "core/quat.hpp"

namespace mathc::num {

/// C = A (x) B for a real bilinear product `p`, with A = Ar + i*Ai and B = Br + i*Bi:
///   standard mode  Cr = p(Ar,Br) - p(Ai,Bi),  Ci = p(Ai,Br) + p(Ar,Bi)
///   dual mode      Cr = p(Ar,Br),             Ci = p(Ai,Br) + p(Ar,Bi)
template <class RealProduct>
cquat complexify(RealProduct p, const cquat& a, const cquat& b, quat_mode mode) {
  quat const ar = a.real(), ai = a.imag(), br = b.real(), bi = b.imag();
  quat re = p(ar, br);
  if (mode == quat_mode::standard) re -= p(ai, bi);
  return make_cquat(re, p(ai, br) + p(ar, bi));
}

}  // namespace mathc::num
