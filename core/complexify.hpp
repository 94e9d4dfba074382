// SPDX-License-Identifier: GPL-2.0-or-later
// core/complexify.hpp: the mode rule that extends a real bilinear product of quaternions to complex ones.
// Twin: symbolic/complexify.hpp. Definition: docs/algebra.md, "Complex quaternions and QuaternionMode".
#pragma once

#include "core/lang/mode.hpp"
#include "core/quat.hpp"

#include <utility>

namespace mathc::num {

/// (Cr, Ci) of C = A (x) B for a real bilinear product `p`, with A = Ar + i*Ai and B = Br + i*Bi:
///   standard mode  Cr = p(Ar,Br) - p(Ai,Bi),  Ci = p(Ai,Br) + p(Ar,Bi)
///   dual mode      Cr = p(Ar,Br),             Ci = p(Ai,Br) + p(Ar,Bi)
/// for any real quaternion `Q` of four entries p gives: a `quat`, or four columns of lanes.
template <class RealProduct, class Q>
auto complexify_parts(RealProduct p, const Q& ar, const Q& ai, const Q& br, const Q& bi, quat_mode mode) {
  auto re = p(ar, br), im = p(ai, br);
  auto const cross = p(ar, bi);
  for (int k = 0; k < 4; ++k) im[k] += cross[k];
  if (mode == quat_mode::standard) {
    auto const imaginary_squared = p(ai, bi);
    for (int k = 0; k < 4; ++k) re[k] -= imaginary_squared[k];
  }
  return std::pair{std::move(re), std::move(im)};
}

/// `A (x) B` of complex quaternions by complexify_parts.
template <class RealProduct>
cquat complexify(RealProduct p, const cquat& a, const cquat& b, quat_mode mode) {
  auto const [re, im] = complexify_parts(p, quat(a.real()), quat(a.imag()), quat(b.real()), quat(b.imag()), mode);
  return make_cquat(re, im);
}

}  // namespace mathc::num
