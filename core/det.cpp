// SPDX-License-Identifier: GPL-2.0-or-later
#include "core/det.hpp"

#include "core/hamilton.hpp"

namespace mathc::num {

quat det(const cquat& a) {
  quat const ar = a.real(), ai = a.imag();
  return hamilton(conj(ai), ar) + hamilton(conj(ar), ai);
}

}  // namespace mathc::num
